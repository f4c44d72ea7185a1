// Test mode (classroom.md): `/?emulate=quest3` installs IWER's emulated Meta Quest 3 with its
// controllers before the client starts, over Chromium's own navigator.xr (forceInstall: without it
// IWER steps aside and requestSession finds no hardware). A test moves the device and its controllers
// through window.c3dXR.device (IWER's XRDevice).
export async function installEmulation() {
  const mode = new URLSearchParams(location.search).get('emulate');
  if (mode !== 'quest3') return null;
  const { XRDevice, metaQuest3 } = await import('iwer');
  const device = new XRDevice(metaQuest3);
  device.stereoEnabled = true;   // two eyes, as the headset has (IWER draws one view unless asked)
  device.installRuntime({ forceInstall: true });
  return device;
}
