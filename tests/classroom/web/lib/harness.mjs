// A test file's frame: steps that check values, cleanups that always run (browser, server), a summary
// of what failed, exit code 0 or 1. `waitFor` polls state in the page (never a blind sleep) and says
// what it waited for when it times out.
export async function runTest(name, body) {
  const failures = [];
  const cleanups = [];
  const t = {
    log: (...args) => console.log(`  ${args.join(' ')}`),
    check(condition, what, detail = '') {
      if (condition) {
        console.log(`  ok: ${what}`);
      } else {
        failures.push(`${what}${detail ? `: ${detail}` : ''}`);
        console.log(`  FAILED: ${what}${detail ? `: ${detail}` : ''}`);
      }
      return condition;
    },
    cleanup(fn) { cleanups.push(fn); },
  };
  console.log(`${name}`);
  const started = Date.now();
  try {
    await body(t);
  } catch (error) {
    failures.push(`stopped: ${error.stack ?? error}`);
    console.log(`  FAILED (stopped): ${error.stack ?? error}`);
  }
  for (const fn of cleanups.reverse()) {
    try {
      await fn();
    } catch (error) {
      failures.push(`cleanup: ${error.message ?? error}`);
      console.log(`  FAILED (cleanup): ${error.message ?? error}`);
    }
  }
  const seconds = ((Date.now() - started) / 1000).toFixed(1);
  if (failures.length) {
    console.log(`${name}: ${failures.length} FAILED (${seconds} s)\n  - ${failures.join('\n  - ')}`);
    process.exit(1);
  }
  console.log(`${name}: passed (${seconds} s)`);
  process.exit(0);
}

/** Waits until fn(...args), run in the page, is truthy; returns its value. */
export async function waitFor(page, what, fn, args = [], timeout = 20000) {
  try {
    const handle = await page.waitForFunction(fn, { timeout, polling: 50 }, ...args);
    return await handle.jsonValue();
  } catch (error) {
    let state = '';
    try {
      state = JSON.stringify(await page.evaluate(() => window.c3d
        ? { state: window.c3d.state, user: window.c3d.user, status: window.c3d.status(), selection: window.c3d.selection(), error: window.c3d.lastError }
        : window.c3dTeacher ? { watching: window.c3dTeacher.watching, replay: window.c3dTeacher.replay } : null));
    } catch { /* the page may be gone */ }
    throw new Error(`timed out after ${timeout} ms waiting for ${what} (page: ${state}): ${error.message.split('\n')[0]}`);
  }
}

export function near(a, b, tolerance = 1e-6) {
  return Array.isArray(a) && Array.isArray(b) && a.length === b.length && a.every((v, i) => Math.abs(v - b[i]) <= tolerance);
}
