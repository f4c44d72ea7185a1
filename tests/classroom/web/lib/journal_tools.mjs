// The project's command-line tools on a room's journal, as a teacher would run them after class:
// c3d-grade, `c3d replay --verify`, `c3d journal export`, `c3d-sim replay --snapshot`.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { C3D_BINARY, GRADE_BINARY, SIM_BINARY, requireFromWeb } from './paths.mjs';

const { PNG } = requireFromWeb('pngjs');

/** The room's journal downloaded through the teacher's API into a fresh directory: its path. */
export async function downloadJournal(api, room) {
  const dir = mkdtempSync(join(tmpdir(), 'c3d-journal-'));
  const path = join(dir, `${room}.sqlite`);
  writeFileSync(path, await api.journal(room));
  return path;
}

/** c3d-grade's tasks for the one session. */
export function gradeTasks(exercise, journal) {
  const out = `${journal}.grade.json`;
  execFileSync(GRADE_BINARY, [exercise, journal, '--json', out], { stdio: ['ignore', 'pipe', 'pipe'] });
  const result = JSON.parse(readFileSync(out, 'utf8'));
  return (result.sessions ?? [])[0]?.tasks ?? [];
}

/** `c3d replay --verify`: {status, output}. */
export function replayVerify(journal) {
  const r = spawnSync(C3D_BINARY, ['replay', '--verify', journal], { encoding: 'utf8' });
  return { status: r.status, output: `${r.stdout}${r.stderr}` };
}

/** The journal's records as JSON objects (`c3d journal export`), the header first. */
export function exportRecords(journal) {
  const text = execFileSync(C3D_BINARY, ['journal', 'export', '--no-checkpoints', journal], { encoding: 'utf8', maxBuffer: 256 << 20 });
  return text.split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
}

/** An event record's data whatever the export's spelling ({key: data} or {event: {key, data}}). */
export function eventData(record, key) {
  if (record[key] !== undefined) return record[key];
  if (record.event?.key === key) return record.event.data ?? record.event;
  return undefined;
}

/** `c3d-sim replay --view VIEW --snapshot end`: the PNG, decoded ({width, height, data}). */
export function renderSnapshot(journal, view, size = '320x200') {
  const dir = mkdtempSync(join(tmpdir(), 'c3d-sim-'));
  execFileSync(SIM_BINARY, ['replay', journal, '-o', dir, '--view', view, '--snapshot', 'end', '--size', size], { stdio: ['ignore', 'pipe', 'pipe'] });
  const file = readdirSync(dir).find((f) => f.endsWith('.png'));
  if (!file) throw new Error(`c3d-sim wrote no PNG into ${dir}`);
  return { path: join(dir, file), png: PNG.sync.read(readFileSync(join(dir, file))) };
}

/** How many pixels differ from the picture's most common colour (what is drawn over the background). */
export function drawnPixels(png) {
  const counts = new Map();
  const key = (i) => (png.data[i] << 16) | (png.data[i + 1] << 8) | png.data[i + 2];
  for (let i = 0; i < png.data.length; i += 4) counts.set(key(i), (counts.get(key(i)) ?? 0) + 1);
  const background = [...counts].sort((a, b) => b[1] - a[1])[0][0];
  return png.width * png.height - counts.get(background);
}
