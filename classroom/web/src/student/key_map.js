// The browser's keys onto the desktop key map (core/interaction/desktop_rig.h): the names the server's
// DesktopRig knows. Other keys are not sent.
const BY_KEY = {
  ArrowLeft: 'left', ArrowRight: 'right', ArrowUp: 'up', ArrowDown: 'down',
  PageUp: 'page_up', PageDown: 'page_down', Home: 'home', End: 'end', ' ': 'space',
  0: '0', 1: '1', w: 'w', e: 'e', d: 'd', g: 'g', t: 't', r: 'r',
};

export function desktopKeyName(event) {
  if (event.ctrlKey || event.altKey || event.metaKey) return null;   // browser shortcuts stay the browser's
  const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
  return BY_KEY[key] ?? null;
}

/**
 * Sends key-downs and key-ups of the map's keys. Auto-repeat of the movement keys is sent (the rig
 * steps once per down); a held space is one press, not many.
 */
export function attachKeys(target, onKey, isTyping) {
  const held = new Set();
  const handler = (down) => (event) => {
    if (isTyping(event)) return;
    const name = desktopKeyName(event);
    if (!name) return;
    event.preventDefault();
    if (down && name === 'space' && held.has(name)) return;
    if (down) held.add(name);
    else held.delete(name);
    onKey(name, down);
  };
  const onDown = handler(true);
  const onUp = handler(false);
  target.addEventListener('keydown', onDown);
  target.addEventListener('keyup', onUp);
  // A key held while the window loses focus would never be released: release it.
  const onBlur = () => {
    for (const name of held) onKey(name, false);
    held.clear();
  };
  window.addEventListener('blur', onBlur);
  return () => {
    target.removeEventListener('keydown', onDown);
    target.removeEventListener('keyup', onUp);
    window.removeEventListener('blur', onBlur);
  };
}
