import { motionPage } from './exportCss.js';
import { checkMotionOptions, motionPlan, num } from './motionPlan.js';

/** Where an exported page loads GSAP from: written at the top of the page, for the user to change. */
export const GSAP_URL = 'https://cdn.jsdelivr.net/npm/gsap@3.15.1/dist';

/**
 * The car's motion with GSAP's MotionPathPlugin: a timeline whose tween moves the element along
 * the path (`align` to it, centred, `autoRotate`), the timing as a CustomEase (the CSS easing's
 * own cubic Bézier, or the piecewise-linear progress within 0.25 px); ping-pong adds the way
 * back, the same ease reversed, the car turned round. The page keeps the timeline as
 * `window.cpsTimeline`, so a script can seek it.
 * @param {{ doc: import('../state/document.js').Doc }} work
 * @param {import('./exportCss.js').MotionOptions & { url?: string }} [options] url: where GSAP's files are
 * @returns {{ filename: string, mime: string, text: string }}
 */
export function exportGsap({ doc }, options = {}) {
  const { selector } = checkMotionOptions(options);
  const plan = motionPlan(doc, { loop: options.loop });
  const script = gsapScript(doc, plan, options.page ? '#follower' : selector, options.page ? '#cps-road' : selector + '-path');
  if (!options.page) {
    const imports = [
      "import { gsap } from 'gsap';",
      "import { MotionPathPlugin } from 'gsap/MotionPathPlugin';",
      "import { CustomEase } from 'gsap/CustomEase';",
    ];
    return { filename: 'cardinal-path.gsap.js', mime: 'text/javascript', text: snippet(plan, selector, imports, script) };
  }
  const url = options.url ?? GSAP_URL;
  const libraries = ['gsap.min.js', 'MotionPathPlugin.min.js', 'CustomEase.min.js']
    .map((f) => `<script src="${url}/${f}"></script>`)
    .join('\n');
  const page = motionPage(doc, plan, '', options)
    .replace('<path d=', '<path id="cps-road" d=')
    .replace(
      '<meta charset="utf-8">',
      `<meta charset="utf-8">\n<!-- GSAP: change this address to load it from elsewhere -->\n${libraries}`,
    )
    .replace('</body>', `<script>\n${script}\n</script>\n</body>`);
  return { filename: 'cardinal-path.gsap.html', mime: 'text/html', text: page };
}

/**
 * @param {import('../state/document.js').Doc} doc @param {ReturnType<typeof motionPlan>} plan
 * @param {string} target the element moved @param {string} road the path element it follows
 */
function gsapScript(doc, plan, target, road) {
  const [out, back] = easePaths(doc, plan);
  const motion = (/** @type {string} */ extra) =>
    `motionPath: { path: ${JSON.stringify(road)}, align: ${JSON.stringify(road)}, alignOrigin: [0.5, 0.5], autoRotate: ${extra}, resolution: 100 }`;
  const repeat = plan.loop === 'once' ? 0 : -1;
  const lines = [
    `// Cardinal Path Studio: the car's motion with GSAP, one pass in ${num(plan.duration)} s, ${plan.loop}.`,
    'gsap.registerPlugin(MotionPathPlugin, CustomEase);',
    `const tl = gsap.timeline({ repeat: ${repeat} });`,
    `tl.to(${JSON.stringify(target)}, { duration: ${num(plan.duration)}, ease: CustomEase.create('cps-out', '${out}'), ${motion('true')} });`,
  ];
  if (plan.loop === 'pingpong') {
    lines.push(
      // GSAP's autoRotate follows the way it travels, so from end to start the car faces back.
      '// The way back: the same timing reversed (start 1 to end 0), the car facing its way.',
      `tl.to(${JSON.stringify(target)}, { duration: ${num(plan.duration)}, ease: CustomEase.create('cps-back', '${back}'), ${motion('true').replace('alignOrigin', 'start: 1, end: 0, alignOrigin')} });`,
    );
  }
  lines.push('window.cpsTimeline = tl;');
  return lines.join('\n');
}

/**
 * A snippet for the user's own project: the module imports, the markup it expects (the path data
 * written out, to put in an SVG path with the selector's class and '-path'), then the script.
 * @param {ReturnType<typeof motionPlan>} plan @param {string} selector the element moved
 * @param {string[]} imports @param {string} script
 */
export function snippet(plan, selector, imports, script) {
  // The path element's selector is the car's with '-path': for '.car' a class, for '#car' an id.
  const simple = /^([.#])([\w-]+)$/.exec(selector);
  const attribute = simple ? `${simple[1] === '.' ? 'class' : 'id'}="${simple[2]}-path" ` : '';
  return [
    ...imports,
    '',
    `// It moves ${selector} along the SVG path ${selector}-path, which must have this d (the exact`,
    `// curve, in px of the SVG's user space), in an <svg> whose origin is the car's containing block's:`,
    `//   <svg style="position: absolute; left: 0; top: 0; overflow: visible"><path ${attribute}d="…"/></svg>`,
    `export const pathData = ${JSON.stringify(plan.d)};`,
    '',
    script,
  ].join('\n');
}

/**
 * The ease of the pass and of the pass backwards as CustomEase path data.
 * @param {import('../state/document.js').Doc} doc @param {ReturnType<typeof motionPlan>} plan
 * @returns {[string, string]}
 */
function easePaths(doc, plan) {
  const { bezier } = plan;
  if (bezier) {
    const [x1, y1, x2, y2] = bezier.map(num);
    const [r1, s1, r2, s2] = [1 - bezier[2], 1 - bezier[3], 1 - bezier[0], 1 - bezier[1]].map(num);
    return [`M0,0 C${x1},${y1} ${x2},${y2} 1,1`, `M0,0 C${r1},${s1} ${r2},${s2} 1,1`];
  }
  const { t, d } = plan.progress();
  const out = Array.from(t, (x, i) => `${i === 0 ? 'M' : 'L'}${num(x)},${num(d[i])}`).join(' ');
  const back = Array.from(t, (_, i) => t.length - 1 - i)
    .map((j, i) => `${i === 0 ? 'M' : 'L'}${num(1 - t[j])},${num(1 - d[j])}`)
    .join(' ');
  return [out, back];
}
