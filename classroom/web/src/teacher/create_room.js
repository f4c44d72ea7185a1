// Making a room: a name, an exercise from GET /api/exercises (or none), one room per student or one
// shared; the answer's join code is shown.
import * as F from './room_fields.js';
import { el } from './dom.js';

export async function setUpCreateRoom(form, api, { onCreated, onError }) {
  const select = form.elements.exercise;
  try {
    const exercises = await api.exercises();
    select.replaceChildren(el('option', { value: '' }, '(none)'),
      ...exercises.map((ex) => el('option', { value: F.exerciseId(ex) }, F.exerciseTitle(ex))));
  } catch (error) {
    onError(error.message);
  }
  form.onsubmit = async (event) => {
    event.preventDefault();
    const spec = { name: form.elements.name.value.trim() };
    if (!spec.name) return;
    if (select.value) spec.exercise = select.value;
    if (form.elements.per_student.checked) spec.per_student = true;
    try {
      const answer = await api.createRoom(spec);
      form.querySelector('.created').textContent = `room ${answer.room ?? '?'}: join code ${answer.code ?? '?'}`;
      onCreated(answer);
    } catch (error) {
      onError(error.message);
    }
  };
}
