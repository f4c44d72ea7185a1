// The binary geometry frame reader (classroom/web/src/scene/geometry_frame.js) in node, without a
// browser or server: a frame as docs/classroom.md lays it out is read back exactly; truncated,
// inconsistent or foreign frames are refused with a FrameError, never read past their end.
import { runTest } from './lib/harness.mjs';
import { WEB_DIR } from './lib/paths.mjs';
import { pathToFileURL } from 'node:url';
import { join } from 'node:path';

const { parseGeometryFrame, FrameError, GEOMETRY_MAGIC } = await import(pathToFileURL(join(WEB_DIR, 'src', 'scene', 'geometry_frame.js')).href);

/** A frame: parts [{kind, positions, normals?, indices?}], written field by field. */
function makeFrame(id, rev, parts) {
  const idBytes = new TextEncoder().encode(id);
  const padded = Math.ceil(idBytes.length / 4) * 4;
  let size = 12 + padded;
  for (const p of parts) size += 12 + p.positions.length * 4 + (p.normals?.length ?? 0) * 4 + (p.indices?.length ?? 0) * 4;
  const buffer = new ArrayBuffer(size);
  const view = new DataView(buffer);
  view.setUint32(0, GEOMETRY_MAGIC, true);
  view.setUint32(4, rev, true);
  view.setUint16(8, idBytes.length, true);
  view.setUint16(10, parts.length, true);
  new Uint8Array(buffer, 12, idBytes.length).set(idBytes);
  let o = 12 + padded;
  for (const p of parts) {
    view.setUint32(o, p.kind, true);
    view.setUint32(o + 4, p.positions.length / 3, true);
    view.setUint32(o + 8, p.indices?.length ?? 0, true);
    o += 12;
    for (const list of [p.positions, p.normals ?? []]) for (const v of list) { view.setFloat32(o, v, true); o += 4; }
    for (const i of p.indices ?? []) { view.setUint32(o, i, true); o += 4; }
  }
  return buffer;
}

await runTest('geometry frames: read exactly, refused when malformed', async (t) => {
  const strip = { kind: 2, positions: [0, 0, 0, 1, 0.5, 0.25, 2, 1, 0.5] };
  const tri = { kind: 1, positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], normals: [0, 0, 1, 0, 0, 1, 0, 0, 1], indices: [0, 1, 2] };
  const frame = parseGeometryFrame(makeFrame('curve_7', 3, [strip, tri]));
  t.check(frame.id === 'curve_7' && frame.rev === 3 && frame.parts.length === 2, 'id, rev and part count', JSON.stringify({ id: frame.id, rev: frame.rev }));
  t.check(frame.parts[0].kind === 2 && [...frame.parts[0].positions].join() === strip.positions.join(), 'the line strip\'s vertices');
  t.check(frame.parts[1].kind === 1 && [...frame.parts[1].indices].join() === '0,1,2' && [...frame.parts[1].normals].join() === tri.normals.join(), 'the triangles\' normals and indices');
  const unicode = parseGeometryFrame(makeFrame('Kreis_ä', 1, [{ kind: 3, positions: [0, 0, 0, 1, 1, 1] }]));
  t.check(unicode.id === 'Kreis_ä' && unicode.parts[0].kind === 3, 'a UTF-8 id (padding to 4 bytes) and a closed loop');

  const refuses = (what, buffer) => {
    try {
      parseGeometryFrame(buffer);
      t.check(false, `refuses ${what}`, 'it was read');
    } catch (error) {
      t.check(error instanceof FrameError, `refuses ${what}`, String(error));
    }
  };
  const good = makeFrame('c', 1, [tri]);
  for (const cut of [0, 4, 11, 15, 30, good.byteLength - 1]) refuses(`a frame cut at byte ${cut}`, good.slice(0, cut));
  const badMagic = good.slice(0);
  new DataView(badMagic).setUint32(0, 0x12345678, true);
  refuses('a wrong magic number', badMagic);
  refuses('an index past the vertices', makeFrame('c', 1, [{ ...tri, indices: [0, 1, 3] }]));
  refuses('an unknown part kind', makeFrame('c', 1, [{ kind: 9, positions: [0, 0, 0] }]));
  refuses('a non-finite vertex', makeFrame('c', 1, [{ kind: 2, positions: [0, NaN, 0, 1, 1, 1] }]));
  const lying = makeFrame('c', 1, [strip]);
  new DataView(lying).setUint32(20, 1e9, true);   // the vertex count of the first part (after 12 + 4 id bytes and its kind)
  refuses('a vertex count larger than the frame', lying);
});
