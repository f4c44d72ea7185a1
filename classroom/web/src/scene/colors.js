// Colours of docs/interaction.md: users by index (user_colors.h), the selection gold, the highlight white.
export const USER_COLORS = ['#d62728', '#1f77b4', '#2ca02c', '#ff7f0e', '#9467bd', '#17becf', '#8c564b', '#e377c2'];
export const SELECTION_COLOR = '#ffd700';
export const HIGHLIGHT_COLOR = '#ffffff';
export const PREVIEW_COLOR = '#a0a0a0';

const CSS_COLOR = /^#[0-9a-fA-F]{6}$/;

export function userColor(index) {
  const i = Number.isInteger(index) && index >= 0 ? index : 0;
  return USER_COLORS[i % USER_COLORS.length];
}

/** A colour the server sent ("#rrggbb", or [r, g, b] in 0..1), else the fallback. */
export function colorOr(value, fallback) {
  if (typeof value === 'string' && CSS_COLOR.test(value)) return value;
  if (Array.isArray(value) && value.length >= 3 && value.every((c) => typeof c === 'number' && c >= 0 && c <= 1)) {
    const hex = (c) => Math.round(c * 255).toString(16).padStart(2, '0');
    return `#${hex(value[0])}${hex(value[1])}${hex(value[2])}`;
  }
  return fallback;
}
