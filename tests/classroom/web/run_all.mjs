// Runs every *.test.mjs here, one node process each (each starts its own server and browser), and
// exits 1 if any failed.
import { readdirSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const only = process.argv.slice(2);
const tests = readdirSync(here).filter((f) => f.endsWith('.test.mjs') && (only.length === 0 || only.some((o) => f.includes(o)))).sort();
const failed = [];
for (const test of tests) {
  const r = spawnSync(process.execPath, [join(here, test)], { stdio: 'inherit' });
  if (r.status !== 0) failed.push(test);
}
console.log(failed.length ? `FAILED: ${failed.join(', ')}` : `all ${tests.length} passed`);
process.exit(failed.length ? 1 : 0);
