/** Colours and sizes of everything drawn on the canvas, in CSS px. */
export const THEME = Object.freeze({
  background: '#fbfaf7',
  curve: '#1d4ed8',
  curveWidth: 3,
  hover: '#f59e0b',
  polygon: '#9ca3af',
  samples: '#0f766e',
  sampleRadius: 2.5,
  point: '#dc2626',
  pointSelected: '#111827',
  pointRadius: 6,
  tangent: '#7c3aed',
  handle: '#db2777',
  phantom: '#6b7280',
  ghosts: ['#ef4444', '#f97316', '#22c55e', '#0ea5e9', '#8b5cf6'],
  label: '#374151',
  font: '12px system-ui, "Noto Sans CJK SC", sans-serif',
});
