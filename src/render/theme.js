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
  ghostWidth: 1.5,
  label: '#374151',
  font: '12px system-ui, "Noto Sans CJK SC", sans-serif',
  /** The head of a tangent arrow: its length back along the tangent and half its base. */
  arrowhead: Object.freeze({ length: 7, halfWidth: 3.5 }),
  /**
   * The compare legend, in the top right corner: a plate `margin` from the canvas's top and right
   * edges; in it one row per curve, `rowHeight` apart, each a swatch line `swatchLength` long, then
   * `swatchGap`, then the text. pad* is the plate's padding around the rows. Its font is `font`.
   */
  legend: Object.freeze({
    margin: 8,
    padLeft: 8,
    padRight: 16,
    padY: 3,
    rowHeight: 18,
    swatchLength: 24,
    swatchGap: 6,
    // On a canvas this narrow (a phone: the page's 720 px breakpoint) the Controls button sits in
    // the top right corner: the plate starts below it.
    narrowWidth: 720,
    narrowTop: 52,
  }),
  /** Equal-time ticks across the path: half-lengths (CSS px) of the Δt ticks and the whole seconds'. */
  timeTicks: Object.freeze({ colour: '#111827', width: 1.5, short: 6, long: 11 }),
  /**
   * The path coloured by speed and its legend: a bar `width` × `height` on a `plate`, `margin`
   * inside the grid's rulers, top left; `bands` colours from `stops` (viridis without its pale
   * yellow end: a sequence colour-blind readers can order, dark enough on the canvas), slow first.
   */
  speedLegend: Object.freeze({
    margin: 14,
    width: 140,
    height: 8,
    bands: 24,
    plate: 'rgba(251, 250, 247, 0.9)',
    stops: Object.freeze(['#440154', '#3b528b', '#21918c', '#27ad81', '#5ec962', '#a0da39']),
  }),
  /** The compare-families ghosts, one colour per family (Okabe–Ito), and the segments a drag changed. */
  families: Object.freeze({
    cardinal: '#d55e00',
    'kochanek-bartels': '#cc79a7',
    'b-spline': '#009e73',
    natural: '#56b4e9',
  }),
  changed: '#facc15',
  /**
   * The curvature comb: its teeth, the line through their tips (a tooth is cut at maxTooth px on
   * screen: near a cusp κ grows without bound), and the marks of joints that are not G¹.
   */
  comb: Object.freeze({ tooth: 'rgba(124, 58, 237, 0.35)', tips: '#7c3aed', joint: '#b91c1c', jointSize: 9, maxTooth: 150 }),
  /** Ticks at equal u (dots) and at equal arc length (bars across the path). */
  param: Object.freeze({ equalU: '#0f766e', equalS: '#525252', dot: 3.5, bar: 7 }),
  /** The four blending functions, p_{k−1} … p_{k+2} (Okabe–Ito: told apart with any colour vision). */
  basis: Object.freeze(['#0072b2', '#d55e00', '#009e73', '#cc79a7']),
  /**
   * The plots on canvases of their own (the car panel's two, the matrix panel's κ(s) and
   * |P′(u)|): the set profile, the speed measured on screen, the car's place now; axes with ticks
   * and a title. `margin` leaves room for the tick labels (left, bottom) and the title (top), CSS px.
   */
  plot: Object.freeze({
    background: '#fff',
    axis: '#9ca3af',
    gridLine: '#f1f5f9',
    profile: '#1d4ed8',
    trace: '#0f766e',
    now: '#dc2626',
    text: '#374151',
    font: '11px system-ui, "Noto Sans CJK SC", sans-serif',
    margin: Object.freeze({ left: 40, right: 18, top: 18, bottom: 28 }),
  }),
  /**
   * The grid: minor lines, every 5th or 10th (major) line, the axes x = 0 and y = 0, and the
   * rulers along the top and left edges (`rulerSize` CSS px wide) with the major lines' values.
   */
  grid: Object.freeze({
    minor: '#efede7',
    major: '#dedad0',
    axis: '#b8b3a6',
    ruler: 'rgba(251, 250, 247, 0.92)',
    rulerSize: 16,
    label: '#6b7280',
    font: '10px system-ui, "Noto Sans CJK SC", sans-serif',
  }),
  /** A snapping guide: the thin line from the point aligned with to the snapped one. */
  guide: Object.freeze({ colour: '#e11d48', width: 1, dash: Object.freeze([4, 3]) }),
  /** The selection box being drawn. */
  box: Object.freeze({ fill: 'rgba(29, 78, 216, 0.08)', line: '#1d4ed8' }),
  /** A sketch being drawn: a pencil line, before it becomes knots. */
  stroke: Object.freeze({ colour: '#111827', width: 2 }),
  /** Points with their own τ: a ring `ringGap` outside the point, and the value beside it. */
  ownValue: Object.freeze({ colour: '#b45309', ringGap: 7, ringWidth: 1.5, dash: Object.freeze([3, 2]) }),
});
