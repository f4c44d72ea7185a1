// The binary geometry frame of docs/classroom.md (little-endian):
//   u32 magic 0x47443343 ("C3DG"), u32 rev, u16 id length, u16 part count,
//   the id in UTF-8 zero-padded to a multiple of 4 bytes, then per part:
//   u32 kind (1 triangles, 2 line strip, 3 closed loop), u32 vertex count, u32 index count,
//   f32 positions (3 per vertex), for triangles f32 normals (3 per vertex) and u32 indices.
// Every length is checked against the buffer: a short or inconsistent frame throws, it never reads
// past the end (the caller drops the frame and keeps going).
export const GEOMETRY_MAGIC = 0x47443343;
export const PART_TRIANGLES = 1;
export const PART_LINE_STRIP = 2;
export const PART_CLOSED_LOOP = 3;

export class FrameError extends Error {}

export function parseGeometryFrame(buffer) {
  const view = new DataView(buffer);
  let offset = 0;
  const need = (bytes) => {
    if (offset + bytes > buffer.byteLength) throw new FrameError(`geometry frame truncated at byte ${offset}`);
  };
  need(12);
  const magic = view.getUint32(0, true);
  if (magic !== GEOMETRY_MAGIC) throw new FrameError('not a geometry frame (magic)');
  const rev = view.getUint32(4, true);
  const idLength = view.getUint16(8, true);
  const partCount = view.getUint16(10, true);
  offset = 12;
  const paddedId = Math.ceil(idLength / 4) * 4;
  need(paddedId);
  const id = new TextDecoder().decode(new Uint8Array(buffer, offset, idLength));
  offset += paddedId;

  const parts = [];
  for (let p = 0; p < partCount; ++p) {
    need(12);
    const kind = view.getUint32(offset, true);
    const vertexCount = view.getUint32(offset + 4, true);
    const indexCount = view.getUint32(offset + 8, true);
    offset += 12;
    if (kind !== PART_TRIANGLES && kind !== PART_LINE_STRIP && kind !== PART_CLOSED_LOOP) {
      throw new FrameError(`unknown part kind ${kind}`);
    }
    need(vertexCount * 12);
    // Copies (slice): the offsets need not be 4-aligned for a typed-array view in every producer.
    const positions = new Float32Array(buffer.slice(offset, offset + vertexCount * 12));
    offset += vertexCount * 12;
    let normals = null;
    let indices = null;
    if (kind === PART_TRIANGLES) {
      need(vertexCount * 12);
      normals = new Float32Array(buffer.slice(offset, offset + vertexCount * 12));
      offset += vertexCount * 12;
      need(indexCount * 4);
      indices = new Uint32Array(buffer.slice(offset, offset + indexCount * 4));
      offset += indexCount * 4;
      for (const i of indices) if (i >= vertexCount) throw new FrameError('triangle index out of range');
    } else if (indexCount !== 0) {
      // Lines carry no indices in the protocol; skip what a producer may have sent anyway.
      need(indexCount * 4);
      offset += indexCount * 4;
    }
    if (!positions.every(Number.isFinite)) throw new FrameError('non-finite vertex');
    parts.push({ kind, positions, normals, indices });
  }
  return { id, rev, parts };
}
