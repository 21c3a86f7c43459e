import { motionPage } from './exportCss.js';
import { checkMotionOptions, motionPlan, num } from './motionPlan.js';

/**
 * The car's motion as Web Animations: a script that puts the element on the exact Bézier path
 * (`offset-path`, centred, facing its way) and calls `element.animate` on `offset-distance` with
 * the timing as the effect's easing; ping-pong alternates, and a second animation turns the car
 * round for the way back, as the CSS export does.
 * @param {{ doc: import('../state/document.js').Doc }} work
 * @param {import('./exportCss.js').MotionOptions} [options]
 * @returns {{ filename: string, mime: string, text: string }}
 */
export function exportWaapi({ doc }, options = {}) {
  const { selector } = checkMotionOptions(options);
  const plan = motionPlan(doc, { loop: options.loop });
  if (!options.page) {
    return { filename: 'cardinal-path.js', mime: 'text/javascript', text: motionScript(plan, selector) };
  }
  const script = `<script type="module">\n${motionScript(plan, '#follower')}\n</script>`;
  return {
    filename: 'cardinal-path.html',
    mime: 'text/html',
    text: motionPage(doc, plan, '', options).replace('</body>', `${script}\n</body>`),
  };
}

/**
 * @param {ReturnType<typeof motionPlan>} plan
 * @param {string} selector
 */
export function motionScript(plan, selector) {
  const ms = num(plan.duration * 1000);
  const lines = [
    `// Cardinal Path Studio: the car's motion, one pass in ${num(plan.duration)} s, ${plan.loop} (Web Animations).`,
    `// Coordinates are px of the element's containing block; the element's centre follows the path.`,
    `const car = document.querySelector(${JSON.stringify(selector)});`,
    `car.style.offsetPath = ${JSON.stringify(`path('${plan.d || 'M0,0'}')`)};`,
    `car.style.offsetAnchor = '50% 50%';`,
    `car.style.offsetRotate = 'auto';`,
  ];
  if (plan.duration > 0) {
    const timing = {
      duration: ms,
      easing: plan.easing,
      iterations: plan.loop === 'once' ? 1 : 'Infinity',
      direction: plan.loop === 'pingpong' ? 'alternate' : 'normal',
      fill: plan.loop === 'once' ? 'forwards' : 'none',
    };
    const options = `{ duration: ${timing.duration}, easing: ${JSON.stringify(timing.easing)}, iterations: ${timing.iterations}, direction: '${timing.direction}', fill: '${timing.fill}' }`;
    lines.push(`car.animate([{ offsetDistance: '0%' }, { offsetDistance: '100%' }], ${options});`);
    if (plan.loop === 'pingpong') {
      lines.push(
        '// Turned round for the way back: alternate alone would drive it backwards.',
        `car.animate([{ offsetRotate: 'auto', easing: 'step-end' }, { offsetRotate: 'reverse', offset: 0.5 }, { offsetRotate: 'reverse' }], { duration: ${num(2 * plan.duration * 1000)}, iterations: Infinity });`,
      );
    }
  }
  return lines.join('\n');
}
