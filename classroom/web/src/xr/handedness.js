// Which hand holds the pen in a headset. Right-handed (the default, classroom.md): the right
// controller or hand is the pen, the left holds the PIP; left-handed swaps them. `?hand=left` or
// `?hand=right` in the address wins; otherwise the page remembers the student's last choice
// (localStorage), so a headset keeps it across visits.
const KEY = 'c3d.hand';
const HANDS = ['right', 'left'];

function stored() {
  try {
    return localStorage.getItem(KEY);
  } catch {
    return null;   // storage refused (private mode): the default
  }
}

export function initialHand(search = location.search) {
  const asked = new URLSearchParams(search).get('hand');
  if (HANDS.includes(asked)) {
    rememberHand(asked);
    return asked;
  }
  const remembered = stored();
  return HANDS.includes(remembered) ? remembered : 'right';
}

export function rememberHand(hand) {
  if (!HANDS.includes(hand)) throw new Error(`hand must be "right" or "left", not ${JSON.stringify(hand)}`);
  try {
    localStorage.setItem(KEY, hand);
  } catch { /* not remembered; still used for this page */ }
}

export function otherHand(hand) {
  return hand === 'left' ? 'right' : 'left';
}

/** The page's toggle button: shows the current hand, switches and remembers it on a click. */
export function attachHandToggle(button, getHand, setHand) {
  const show = () => { button.textContent = `pen in the ${getHand()} hand`; };
  button.hidden = false;
  button.onclick = () => {
    const next = otherHand(getHand());
    rememberHand(next);
    setHand(next);
    show();
  };
  show();
  return show;
}
