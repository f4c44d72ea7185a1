// The real classroom server for a test: `c3d-class serve` on a free port of 127.0.0.1 with a fresh
// data directory (or a given one, for a restart), the built pages and the two-cylinder exercise (and
// any other given). It reads the address and the teacher token from the server's stdout, and stops it
// with SIGTERM, expecting exit code 0 (every journal closed).
import { spawn } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { SERVER_BINARY, WEB_ROOT, TWO_CYLINDERS } from './paths.mjs';

export async function startServer({ dataDir = mkdtempSync(join(tmpdir(), 'c3d-class-web-')), token, port = 0, timeoutMs = 30000, exercises = [] } = {}) {
  const args = ['serve', '--data', dataDir, '--port', String(port), '--host', '127.0.0.1', '--web-root', WEB_ROOT,
    '--exercise', TWO_CYLINDERS, ...exercises.flatMap((e) => ['--exercise', e])];
  if (token) args.push('--teacher-token', token);
  const child = spawn(SERVER_BINARY, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let stdout = '';
  let stderr = '';
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  child.stderr.on('data', (d) => { stderr += d; });
  const ready = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`the server did not print its address and token in ${timeoutMs} ms; stdout: ${stdout} stderr: ${stderr}`)), timeoutMs);
    child.stdout.on('data', (d) => {
      stdout += d;
      const url = /listening on (https?:\/\/[^\s]+)/.exec(stdout);
      const tok = /teacher token: (\S+)/.exec(stdout);
      if (url && tok) {
        clearTimeout(timer);
        resolve({ url: url[1].replace(/\/?$/, '/'), token: tok[1] });
      }
    });
    exited.then(({ code, signal }) => {
      clearTimeout(timer);
      reject(new Error(`the server exited (code ${code}, signal ${signal}) before it listened; stderr: ${stderr}`));
    });
  });
  const { url, token: teacherToken } = await ready;
  return {
    url, token: teacherToken, dataDir, pid: child.pid,
    get stderr() { return stderr; },
    /** SIGTERM, then the exit code (0 expected). Kills with SIGKILL if it does not end in time. */
    async stop(timeoutMs2 = 15000) {
      if (child.exitCode !== null) return { code: child.exitCode, signal: null };
      process.kill(child.pid, 'SIGTERM');
      const timer = setTimeout(() => process.kill(child.pid, 'SIGKILL'), timeoutMs2);
      const result = await exited;
      clearTimeout(timer);
      return result;
    },
  };
}

// A server for test `t`, stopped when the test ends, which then checks that it exited 0.
export async function startServerFor(t, options) {
  const server = await startServer(options);
  t.cleanup(async () => {
    const { code } = await server.stop();
    t.check(code === 0, 'the server exits 0 after SIGTERM', `exit code ${code}`);
  });
  return server;
}
