// Two headsets in one physical room (classroom.md: "several students in one room, in one physical
// room, each place it on the same mark"): their XR reference spaces differ (the second is turned 37
// degrees about the vertical and shifted), each student places the world on the same mark with the
// pen along the mark's arrow, and then the same physical pen pose gives the same world pose in both
// journaled streams (within 1e-6 m), and each page draws the other's pen and head where they
// physically are in its own reference space. Re-placing on another mark moves the world for that
// student alone, and is journaled.
import { runTest, waitFor, near } from './lib/harness.mjs';
import { checkPrerequisites, HELIX_CURVATURE } from './lib/paths.mjs';
import { startServerFor } from './lib/server.mjs';
import { TeacherApi } from './lib/api.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { THREE, openHeadset, setDevice, controllerForTip, expectedPen, waitForPen } from './lib/headset.mjs';
import { HeadsetStudent } from './lib/headset_student.mjs';
import { downloadJournal, exportRecords } from './lib/journal_tools.mjs';

const { Vector3, Quaternion } = THREE;
const up = new Vector3(0, 1, 0);
const yaw = (deg) => new Quaternion().setFromAxisAngle(up, (deg * Math.PI) / 180);

// Each headset's reference space in the room's physical coordinates (metres, y up): the first one's
// is the room's, the second's is turned by 37 degrees and shifted.
const FRAMES = [
  { turn: new Quaternion(), shift: new Vector3(0, 0, 0) },
  { turn: yaw(37), shift: new Vector3(0.4, 0.02, -0.3) },
];
const toXr = (frame, p) => p.clone().applyQuaternion(frame.turn).add(frame.shift);
const rotToXr = (frame, q) => frame.turn.clone().multiply(q);

// The mark on the table and its arrow (the pen along it: 20 degrees left of the room's -z).
const MARK = new Vector3(0.1, 0.75, -0.6);
const ARROW = yaw(20);
const HEADS = [
  { position: new Vector3(-0.3, 1.5, 0.1), quaternion: new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), -0.5) },
  { position: new Vector3(0.45, 1.6, -1.2), quaternion: yaw(180) },
];
const PIP_GRIPS = [new Vector3(-0.5, 1.0, -0.2), new Vector3(0.8, 1.0, -1.0)];
const POINTED = { position: new Vector3(0.25, 0.95, -0.45), quaternion: yaw(-30).multiply(new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), -0.4)) };

await runTest('headsets: two users with different XR origins place on the same mark and agree', async (t) => {
  checkPrerequisites();
  const server = await startServerFor(t, { exercises: [HELIX_CURVATURE] });
  const api = new TeacherApi(server);
  const room = await api.createRoom('one physical room', 'helix-curvature');
  const students = [];
  for (const [i, name] of ['ines', 'jon'].entries()) {
    // One browser each: a page in the background gets no frames, and both headsets run at once.
    const browser = await launchBrowser();
    t.cleanup(() => browser.close());
    const page = await browser.newPage(t.log);
    const user = await openHeadset(page, server, room.code, name);
    t.check(user === i, `${name} is user ${i}`, String(user));
    const frame = FRAMES[i];
    await setDevice(page, 'head', toXr(frame, HEADS[i].position), rotToXr(frame, HEADS[i].quaternion));
    await setDevice(page, 'left', toXr(frame, PIP_GRIPS[i]), rotToXr(frame, new Quaternion()));
    students.push({ name, page, frame, student: new HeadsetStudent(page, { penQuat: rotToXr(frame, ARROW) }) });
  }

  // Each places the world on the mark, pen along the arrow, in their own reference space.
  for (const s of students) {
    const placed = await s.student.place(toXr(s.frame, MARK), 'left');
    t.log(`${s.name} placed: ${JSON.stringify(placed)}`);
  }
  const [a, b] = students;
  t.check(!near(a.student.placement.pos.toArray(), b.student.placement.pos.toArray(), 0.1), 'the two placements differ in XR (the reference spaces do)');

  // The same physical pen pose in both headsets.
  const worlds = [];
  for (const s of students) {
    const q = rotToXr(s.frame, POINTED.quaternion);
    const tipXr = toXr(s.frame, POINTED.position);
    const controller = controllerForTip(tipXr, q);
    s.student.poses.push({ position: controller, quaternion: q });
    await setDevice(s.page, 'right', controller, q);
    const world = expectedPen(s.student.placement, controller, q);
    await waitForPen(s.page, world.position.toArray(), null, `${s.name}'s pen`);
    worlds.push(world);
  }
  const gap = worlds[0].position.distanceTo(worlds[1].position);
  t.check(gap < 1e-6, 'the same physical point is the same world point for both', `${gap} m apart`);
  // The world point of the pointed spot, from the mark: the room's physical offset in the mark's frame.
  const fromMark = POINTED.position.clone().sub(MARK).applyQuaternion(ARROW.clone().invert());
  // Mark frame (y up, -z along the arrow) to the world (z up, x along the arrow): (x, y, z) -> (-z, -x, y).
  const expected = [-fromMark.z, -fromMark.x, fromMark.y];
  t.check(near(worlds[0].position.toArray(), expected, 1e-6), 'and it is where the room says, seen from the mark', `${JSON.stringify(worlds[0].position.toArray())} vs ${JSON.stringify(expected)}`);

  // What each page draws of the other: in its own reference space, where the other physically is.
  for (const [self, other, index] of [[a, b, 1], [b, a, 0]]) {
    const drawn = await waitFor(self.page, `${self.name} drawing ${other.name}'s pen at the pointed spot`, (index, p) => {
      const d = window.c3dXR.drawnAvatar(index);
      return d?.pen && d.head && Math.hypot(d.pen[0] - p[0], d.pen[1] - p[1], d.pen[2] - p[2]) < 1e-5 && d;
    }, [index, toXr(self.frame, POINTED.position).toArray()]);
    const headXr = toXr(self.frame, HEADS[index].position).toArray();
    const headGap = Math.hypot(...drawn.head.map((v, i) => v - headXr[i]));
    t.check(headGap < 1e-5, `${self.name} sees ${other.name}'s head where ${other.name} is`, `${headGap} m off`);
  }

  // The journal: the last pen0 and pen1 samples (the pointed pose) agree.
  let records = exportRecords(await downloadJournal(api, room.room));
  const last = (device) => records.filter((r) => r.sample?.device === device).at(-1)?.sample;
  const [pen0, pen1] = [last('pen0'), last('pen1')];
  const journalGap = Math.hypot(...pen0.pos.map((v, i) => v - pen1.pos[i]));
  t.check(journalGap < 1e-6, 'the journaled pen positions of the two users for the same physical point agree', `${journalGap} m`);
  const rotGap = Math.max(...pen0.rot.map((v, i) => Math.abs(v - pen1.rot[i])));
  t.check(rotGap < 1e-6, 'and so do their rotations', String(rotGap));
  const placementsIn = (list) => list.filter((r) => r.class_placement ?? (r.event?.key === 'class_placement'));
  t.check(placementsIn(records).length === 2, 'two placements journaled, one per user', String(placementsIn(records).length));

  // Re-placing: ines places again on a mark 10 cm further along the arrow; the pointed spot is
  // then 10 cm nearer the origin along the world's x, for her only.
  const further = MARK.clone().add(new Vector3(0, 0, -0.1).applyQuaternion(ARROW));
  await a.student.place(toXr(a.frame, further), 'left');
  const q = rotToXr(a.frame, POINTED.quaternion);
  const controller = controllerForTip(toXr(a.frame, POINTED.position), q);
  await setDevice(a.page, 'right', controller, q);
  const replaced = expectedPen(a.student.placement, controller, q).position.toArray();
  await waitForPen(a.page, replaced, null, 'ines\'s pen after re-placing');
  t.check(near(replaced, [expected[0] - 0.1, expected[1], expected[2]], 1e-6), 're-placed 10 cm along the arrow: the spot is 10 cm less along world x', JSON.stringify(replaced));
  records = exportRecords(await downloadJournal(api, room.room));
  t.check(placementsIn(records).length === 3, 'the re-placement journaled as a third placement', String(placementsIn(records).length));
  for (const s of students) t.check(s.page.errors.length === 0, `no uncaught error in ${s.name}'s page`, s.page.errors.join('; '));
});
