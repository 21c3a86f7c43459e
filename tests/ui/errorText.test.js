import { describe, expect, it } from 'vitest';
import { validateDoc } from '../../src/state/document.js';
import { decodeShare } from '../../src/state/share.js';
import { UserError, valueOf } from '../../src/state/userError.js';
import { errorText } from '../../src/ui/errorText.js';
import { translator } from '../../src/ui/i18n.js';

/** @param {() => unknown} fn */
const caught = (fn) => {
  try {
    fn();
  } catch (e) {
    return e;
  }
  throw new Error('did not throw');
};

describe('errorText', () => {
  it('says a refusal in English exactly as the core does, and in Chinese with the same place and value', () => {
    const e = caught(() => validateDoc({ points: [{ x: 1, y: 'abc' }] }));
    expect(errorText(translator('en'), e)).toBe(/** @type {Error} */ (e).message);
    expect(errorText(translator('zh'), e)).toBe('points[0].y 不是有限数（得到的是 "abc"）');
  });

  it('puts values in the language’s words', () => {
    const e = caught(() => validateDoc({ points: {} }));
    expect(errorText(translator('en'), e)).toBe('points must be a list, got an object');
    expect(errorText(translator('zh'), e)).toBe('points 必须是列表，得到的是一个对象');
    const list = new UserError('doc.notObject', { got: valueOf([1, 2, 3]) }, 'x');
    expect(errorText(translator('zh'), list)).toContain('一个含 3 项的列表');
  });

  it('names an option by its label and its allowed values by their names in the panel', () => {
    const alpha = caught(() => validateDoc({ points: [], alpha: 0.3 }));
    expect(errorText(translator('en'), alpha)).toBe(
      'Parametrization must be uniform (α = 0), centripetal (α = 0.5) or chordal (α = 1), got 0.3',
    );
    expect(errorText(translator('zh'), alpha)).toMatch(/^参数化必须是.+、.+或.+，得到的是 0\.3$/);
    const own = caught(() =>
      validateDoc({
        points: [
          { x: 0, y: 0 },
          { x: 1, y: 1, tension: 3 },
        ],
      }),
    );
    expect(errorText(translator('en'), own)).toBe('the Tension τ of p₁ must be in [0, 1], got 3');
    expect(errorText(translator('zh'), own)).toBe('p₁ 的张力 τ 必须在 [0, 1] 内，得到的是 3');
    const grain = caught(() => validateDoc({ points: [], grain: 2.5 }));
    expect(errorText(translator('zh'), grain)).toContain('插值密度');
  });

  it('a damaged link, in Chinese', () => {
    expect(
      errorText(
        translator('zh'),
        caught(() => decodeShare('#path=@@')),
      ),
    ).toBe('链接已损坏（数据无效）');
  });

  it('anything that is not a refusal is said as unexpected, never as a bare English sentence', () => {
    expect(errorText(translator('zh'), new TypeError('x is undefined'))).toBe('发生了意外错误（x is undefined）');
    expect(errorText(translator('en'), new UserError('no.such.code', {}, 'raw'))).toBe('something unexpected went wrong (raw)');
  });
});
