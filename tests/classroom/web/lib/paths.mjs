// Where the tests find things: the repository, the built pages, the server and grader binaries, and
// the npm packages of classroom/web (the tests use its node_modules: one lock file for both).
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { existsSync } from 'node:fs';

export const REPO = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..', '..', '..');
export const WEB_DIR = join(REPO, 'classroom', 'web');
export const WEB_ROOT = process.env.C3D_WEB_ROOT ?? join(WEB_DIR, 'dist');
export const SERVER_BINARY = process.env.C3D_CLASS_BINARY ?? join(REPO, 'build', 'bin', 'c3d-class');
export const GRADE_BINARY = process.env.C3D_GRADE_BINARY ?? join(REPO, 'build', 'bin', 'c3d-grade');
export const C3D_BINARY = process.env.C3D_BINARY ?? join(REPO, 'build', 'bin', 'c3d');
export const SIM_BINARY = process.env.C3D_SIM_BINARY ?? join(REPO, 'build', 'bin', 'c3d-sim');
export const CHROMIUM = process.env.C3D_CHROMIUM ?? '/usr/bin/chromium';
export const TWO_CYLINDERS = join(REPO, 'recordings', 'exercises', 'two-cylinders', 'exercise.json');
export const HELIX_CURVATURE = join(REPO, 'tests', 'classroom', 'web', 'exercises', 'helix-curvature.json');
export const REFERENCE_DIR = join(REPO, 'tests', 'classroom', 'web', 'reference');

export const requireFromWeb = createRequire(join(WEB_DIR, 'package.json'));

/** Fails early, with what to do, when something the tests need is not there. */
export function checkPrerequisites({ grader = false, tools = false } = {}) {
  const missing = [];
  if (tools && !existsSync(C3D_BINARY)) missing.push(`${C3D_BINARY} (set C3D_BINARY)`);
  if (tools && !existsSync(SIM_BINARY)) missing.push(`${SIM_BINARY} (set C3D_SIM_BINARY)`);
  if (!existsSync(join(WEB_ROOT, 'index.html'))) missing.push(`${WEB_ROOT}/index.html (cd classroom/web && npm ci && npm run build)`);
  if (!existsSync(SERVER_BINARY)) missing.push(`${SERVER_BINARY} (set C3D_CLASS_BINARY)`);
  if (grader && !existsSync(GRADE_BINARY)) missing.push(`${GRADE_BINARY} (set C3D_GRADE_BINARY)`);
  if (!existsSync(CHROMIUM)) missing.push(`${CHROMIUM} (set C3D_CHROMIUM)`);
  if (!existsSync(join(WEB_DIR, 'node_modules', 'puppeteer-core'))) missing.push(`${WEB_DIR}/node_modules (npm ci)`);
  if (missing.length) throw new Error(`missing: ${missing.join('; ')}`);
}
