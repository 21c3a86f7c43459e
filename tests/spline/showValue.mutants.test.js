// Tests added after mutation testing (npm run mutate): how a user's value is described and
// said in messages: quoted text cut at 40 characters, nothing, objects and lists by kind.
import { describe, expect, it } from 'vitest';
import { formatValue, isValueDescription, showValue, valueOf } from '../../src/spline/showValue.js';

describe('valueOf and showValue', () => {
  it('quote text up to 40 characters whole, and cut a longer one with an ellipsis', () => {
    const q38 = 'x'.repeat(38); // 40 characters with its quotes
    expect(valueOf(q38)).toEqual({ kind: 'text', text: `"${q38}"` });
    expect(showValue(q38 + 'y')).toBe(`"${q38}y`.slice(0, 40) + '…');
    expect(showValue('<b>' + 'z'.repeat(100))).toHaveLength(41);
  });

  it('say nothing, an object and a list of n in English', () => {
    expect(valueOf(undefined)).toEqual({ kind: 'nothing' });
    expect(showValue(undefined)).toBe('nothing');
    expect(showValue({ a: 1 })).toBe('an object');
    expect(showValue([1, 2, 3])).toBe('a list of 3');
    expect(showValue(null)).toBe('null');
    expect(showValue(12n)).toBe('12n');
    expect(showValue(-0.5)).toBe('-0.5');
  });

  it('say descriptions in the words they are given', () => {
    const words = { nothing: '无', object: '对象', list: (n) => `${n} 项列表` };
    expect(formatValue(valueOf([1, 2]), words)).toBe('2 项列表');
    expect(formatValue(valueOf({}), words)).toBe('对象');
    expect(formatValue(valueOf(undefined), words)).toBe('无');
    expect(formatValue(valueOf('a'), words)).toBe('"a"');
  });
});

describe('isValueDescription', () => {
  it('is true for what valueOf returns and false for anything without a string kind', () => {
    for (const v of [undefined, 3, 'a', [1], {}]) expect(isValueDescription(valueOf(v))).toBe(true);
    for (const v of [null, undefined, 'text', 3, { kind: 3 }, {}, []]) expect(isValueDescription(v)).toBe(false);
  });
});
