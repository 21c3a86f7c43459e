/**
 * The UI's words in Chinese and English. Keys are grouped by where they appear; `{name}`
 * placeholders are filled by t(). Text is only ever put into textContent, never innerHTML.
 */
export const MESSAGES = Object.freeze({
  en: {
    'app.title': 'Cardinal Path Studio',
    'app.tagline': 'Cardinal splines, τ and a car',
    'lang.switch': '中文',
    'lang.label': 'Language',
    'panel.toggle': 'Controls',
    'section.curve': 'Curve',
    'section.show': 'Show',
    'section.edit': 'Edit',
    'section.file': 'File',
    'section.matrix': 'The matrix at work',
    'tension.label': 'Tension τ',
    'tension.hint': '0 = Catmull-Rom (round) · 1 = straight chords',
    'grain.label': 'Grain (samples per segment)',
    'closed.label': 'Closed curve',
    'ends.label': 'End condition',
    'ends.duplicate': 'duplicate (p₋₁ = p₀)',
    'ends.reflect': 'reflect (p₋₁ = 2p₀ − p₁)',
    'alpha.label': 'Parametrization',
    'alpha.0': 'uniform (α = 0)',
    'alpha.0.5': 'centripetal (α = 0.5)',
    'alpha.1': 'chordal (α = 1)',
    'drawMode.label': 'Curve drawn as',
    'drawMode.exact': 'exact curve (Bézier form)',
    'drawMode.polyline': 'polyline through the samples',
    'show.samples': 'Interpolated sample points',
    'show.polygon': 'Control polygon',
    'show.tangents': 'Tangent vectors',
    'show.handles': 'Bézier handles',
    'show.phantoms': 'Phantom end points',
    'show.compare': 'Compare tensions (τ = 0 … 1)',
    'generate': 'Generate curve',
    'undo': 'Undo',
    'redo': 'Redo',
    'clear': 'Clear',
    'example.label': 'Example',
    'example.road': 'S-shaped road',
    'example.loop': 'Loop',
    'example.racetrack': 'Racetrack (closed)',
    'example.zigzag': 'Sharp zig-zag',
    'example.load': 'Load example',
    'export.json': 'Export JSON',
    'export.svg': 'Export SVG',
    'export.png': 'Export PNG',
    'import.json': 'Import JSON…',
    'share': 'Copy share link',
    'limits': 'Limits: {points} points, {samples} samples, coordinates within ±{coord} px.',
    'help': 'Click: add a point · drag: move · click the curve: insert · double-click or right-click a point, or Delete: remove · Tab: next point · arrows: nudge (Shift ×10) · Ctrl+Z / Ctrl+Shift+Z: undo / redo',
    'legend.tension': 'τ = {tension}',
    'canvas.empty': 'Click to place control points',
    'canvas.phantom': '(phantom)',
    'canvas.alt': 'Cardinal spline with {points} control points, τ = {tension}, grain {grain}, {closed}, ends {ends}, {alpha} parametrization.',
    'canvas.open': 'open',
    'canvas.closedWord': 'closed',
    'matrix.s': 's = (1 − τ) / 2 = {s}',
    'matrix.pick': 'Hover or select a segment to see its geometry and coefficients.',
    'matrix.segment': 'Segment {k}: p{k} → p{k1}',
    'matrix.geometry': 'Geometry G = [p_{k−1}, p_k, p_{k+1}, p_{k+2}]',
    'matrix.phantom': 'phantom',
    'matrix.coefficients': '[a b c d]ᵀ = M_C · G',
    'matrix.horner': 'Evaluated by Horner: P(u) = ((a·u + b)·u + c)·u + d',
    'matrix.source': 'computed by computeCoefficients() in src/spline/coefficients.js, sampled by writeSamples() in src/spline/sampleSpline.js',
    'matrix.nonuniform': 'α ≠ 0: the tangents come from the knot spacing (Hermite form), not from M_C.',
    'status.saved': 'Saved',
    'status.restored': 'Restored your last work',
    'status.shared': 'Loaded the path from the link',
    'status.corrupt': 'The saved work could not be read ({reason}); the example was loaded instead.',
    'status.saveFailed': 'Could not save ({reason}): your work is kept in this tab only.',
    'status.importFailed': 'Import failed: {reason}. Your work is unchanged.',
    'status.imported': 'Imported {name}',
    'status.linkCopied': 'Share link copied',
    'status.linkReady': 'Share link is in the address bar',
    'status.limit': '{reason}',
    'status.badLink': 'The link could not be read ({reason}); it was ignored.',
  },
  zh: {
    'app.title': 'Cardinal 路径工作室',
    'app.tagline': 'Cardinal 样条、张量 τ 与小车',
    'lang.switch': 'English',
    'lang.label': '语言',
    'panel.toggle': '控制面板',
    'section.curve': '曲线',
    'section.show': '显示',
    'section.edit': '编辑',
    'section.file': '文件',
    'section.matrix': '矩阵与程序的对应',
    'tension.label': '张量 τ',
    'tension.hint': '0 = Catmull-Rom（圆滑）· 1 = 直线弦',
    'grain.label': '插值密度 grain（每段采样点数）',
    'closed.label': '闭合曲线',
    'ends.label': '端点条件',
    'ends.duplicate': '复制端点（p₋₁ = p₀）',
    'ends.reflect': '反射端点（p₋₁ = 2p₀ − p₁）',
    'alpha.label': '参数化',
    'alpha.0': '均匀（α = 0）',
    'alpha.0.5': '向心（α = 0.5）',
    'alpha.1': '弦长（α = 1）',
    'drawMode.label': '曲线绘制方式',
    'drawMode.exact': '精确曲线（贝塞尔形式）',
    'drawMode.polyline': '连接采样点的折线',
    'show.samples': '显示插值点',
    'show.polygon': '控制多边形',
    'show.tangents': '切向量',
    'show.handles': '贝塞尔控制柄',
    'show.phantoms': '隐含端点',
    'show.compare': '比较不同张量（τ = 0 … 1）',
    'generate': '生成曲线',
    'undo': '撤销',
    'redo': '重做',
    'clear': '清空',
    'example.label': '示例',
    'example.road': 'S 形道路',
    'example.loop': '环形',
    'example.racetrack': '赛道（闭合）',
    'example.zigzag': '尖锐锯齿',
    'example.load': '载入示例',
    'export.json': '导出 JSON',
    'export.svg': '导出 SVG',
    'export.png': '导出 PNG',
    'import.json': '导入 JSON…',
    'share': '复制分享链接',
    'limits': '上限：{points} 个控制点，{samples} 个采样点，坐标在 ±{coord} 像素内。',
    'help': '单击：添加控制点 · 拖动：移动 · 单击曲线：插入 · 双击或右键控制点、或按 Delete：删除 · Tab：下一个点 · 方向键：微调（Shift ×10）· Ctrl+Z / Ctrl+Shift+Z：撤销 / 重做',
    'legend.tension': 'τ = {tension}',
    'canvas.empty': '单击画布放置控制点',
    'canvas.phantom': '（隐含）',
    'canvas.alt': 'Cardinal 样条：{points} 个控制点，τ = {tension}，grain {grain}，{closed}，端点 {ends}，{alpha}参数化。',
    'canvas.open': '开放',
    'canvas.closedWord': '闭合',
    'matrix.s': 's = (1 − τ) / 2 = {s}',
    'matrix.pick': '将鼠标悬停在某一段曲线上（或选中控制点）查看其几何向量与系数。',
    'matrix.segment': '第 {k} 段：p{k} → p{k1}',
    'matrix.geometry': '几何向量 G = [p_{k−1}, p_k, p_{k+1}, p_{k+2}]',
    'matrix.phantom': '隐含点',
    'matrix.coefficients': '[a b c d]ᵀ = M_C · G',
    'matrix.horner': '按 Horner 法求值：P(u) = ((a·u + b)·u + c)·u + d',
    'matrix.source': '由 src/spline/coefficients.js 中的 computeCoefficients() 计算，由 src/spline/sampleSpline.js 中的 writeSamples() 采样',
    'matrix.nonuniform': 'α ≠ 0：切向量由节点间距决定（Hermite 形式），不再是 M_C。',
    'status.saved': '已保存',
    'status.restored': '已恢复上次的工作',
    'status.shared': '已从链接载入路径',
    'status.corrupt': '无法读取保存的工作（{reason}），已载入示例。',
    'status.saveFailed': '无法保存（{reason}）：工作仅保留在此标签页中。',
    'status.importFailed': '导入失败：{reason}。当前工作未改变。',
    'status.imported': '已导入 {name}',
    'status.linkCopied': '分享链接已复制',
    'status.linkReady': '分享链接已在地址栏中',
    'status.limit': '{reason}',
    'status.badLink': '无法读取链接（{reason}），已忽略。',
  },
});

/** @typedef {'en' | 'zh'} Lang */

/**
 * The language to start in: `?lang=` forces one, then a saved choice, then the browser's.
 * @param {string} search location.search
 * @param {readonly string[]} languages navigator.languages
 * @param {string | null} saved
 * @returns {Lang}
 */
export function pickLanguage(search, languages, saved) {
  const forced = new URLSearchParams(search).get('lang');
  if (forced === 'zh' || forced === 'en') return forced;
  if (saved === 'zh' || saved === 'en') return saved;
  for (const l of languages) {
    if (/^zh\b/i.test(l)) return 'zh';
    if (/^en\b/i.test(l)) return 'en';
  }
  return 'en';
}

/**
 * @param {Lang} lang
 * @returns {(key: string, vars?: Record<string, string | number>) => string}
 */
export function translator(lang) {
  const table = /** @type {Record<string, string>} */ (MESSAGES[lang]);
  const fallback = /** @type {Record<string, string>} */ (MESSAGES.en);
  return (key, vars) => {
    const text = table[key] ?? fallback[key] ?? key;
    return vars ? text.replace(/\{(\w+)\}/g, (m, name) => (name in vars ? String(vars[name]) : m)) : text;
  };
}
