// Comparing a screenshot with a committed reference: the share of pixels whose colour differs by
// more than `channelTolerance` in any channel must stay under `maxShare`. On a mismatch the actual
// picture and a difference picture (differing pixels red) are written for a look.
import { readFileSync, writeFileSync, existsSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { requireFromWeb } from './paths.mjs';

const { PNG } = requireFromWeb('pngjs');

// `mayUpdate: false` for a picture that must differ from the reference (it never replaces it).
export function comparePng(actualBuffer, referencePath, { channelTolerance = 24, maxShare = 0.001, outDir, mayUpdate = true } = {}) {
  const actual = PNG.sync.read(actualBuffer);
  if (mayUpdate && process.env.C3D_UPDATE_REFERENCE === '1') {
    writeFileSync(referencePath, actualBuffer);
    return { updated: true, share: 0, differing: 0 };
  }
  if (!existsSync(referencePath)) {
    // A missing reference fails (a CI run must not bless whatever it draws); the picture is kept.
    if (outDir) {
      mkdirSync(outDir, { recursive: true });
      writeFileSync(join(outDir, referencePath.split('/').pop().replace(/\.png$/, '.actual.png')), actualBuffer);
    }
    return { share: 1, differing: -1, ok: false, message: `no reference ${referencePath} (C3D_UPDATE_REFERENCE=1 writes it)` };
  }
  const reference = PNG.sync.read(readFileSync(referencePath));
  if (actual.width !== reference.width || actual.height !== reference.height) {
    return { share: 1, differing: -1, message: `size ${actual.width}x${actual.height}, reference ${reference.width}x${reference.height}` };
  }
  const diff = new PNG({ width: actual.width, height: actual.height });
  let differing = 0;
  for (let i = 0; i < actual.data.length; i += 4) {
    const d = Math.max(Math.abs(actual.data[i] - reference.data[i]), Math.abs(actual.data[i + 1] - reference.data[i + 1]),
      Math.abs(actual.data[i + 2] - reference.data[i + 2]));
    const bad = d > channelTolerance;
    if (bad) differing += 1;
    diff.data[i] = bad ? 255 : reference.data[i] / 4;
    diff.data[i + 1] = bad ? 0 : reference.data[i + 1] / 4;
    diff.data[i + 2] = bad ? 0 : reference.data[i + 2] / 4;
    diff.data[i + 3] = 255;
  }
  const share = differing / (actual.width * actual.height);
  const result = { share, differing, ok: share <= maxShare };
  if (!result.ok && outDir) {
    mkdirSync(outDir, { recursive: true });
    const base = referencePath.split('/').pop().replace(/\.png$/, '');
    writeFileSync(join(outDir, `${base}.actual.png`), actualBuffer);
    writeFileSync(join(outDir, `${base}.diff.png`), PNG.sync.write(diff));
    result.message = `see ${outDir}/${base}.actual.png and .diff.png`;
  }
  return result;
}

/** The colour at a pixel of a PNG: [r, g, b]. */
export function pixelAt(buffer, x, y) {
  const png = PNG.sync.read(buffer);
  const i = (Math.round(y) * png.width + Math.round(x)) * 4;
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}
