// Tests added after mutation testing (npm run mutate): the words startState puts in its
// messages (the error's own by default, or the caller's explain), and the view and car it
// opens with when nothing usable is saved.
import { describe, expect, it } from 'vitest';
import { createCar } from '../../src/car/carState.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { startState } from '../../src/state/startState.js';
import { UserError } from '../../src/state/userError.js';

const t = (key, vars) => `${key}${vars ? ' ' + JSON.stringify(vars) : ''}`;
const example = () =>
  makeDoc([
    { x: 1, y: 1 },
    { x: 2, y: 2 },
  ]);
const savedDoc = makeDoc([
  { x: 5, y: 5 },
  { x: 9, y: 9 },
]);

describe('startState messages', () => {
  it("give a damaged link's English message by default", () => {
    const s = startState({ hash: '#path=@@', saved: { status: 'empty' }, example, t });
    expect(s.message).toBe('status.badLink {"reason":"the link is damaged (not valid data)"}');
  });

  it('use the caller’s explain for a damaged link and for corrupt saved data', () => {
    const explain = (e) => `[${/** @type {any} */ (e).code}]`;
    expect(startState({ hash: '#path=@@', saved: { status: 'empty' }, example, t, explain }).message).toBe(
      'status.badLink {"reason":"[link.damaged]"}',
    );
    const error = new UserError('file.newerVersion', {}, 'made by a newer version');
    const corrupt = startState({ hash: '', saved: { status: 'corrupt', reason: 'English', error }, example, t, explain });
    expect(corrupt.message).toBe('status.corrupt {"reason":"[file.newerVersion]"}');
    // without an error object, the English reason is all there is
    const plain = startState({ hash: '', saved: { status: 'corrupt', reason: 'English' }, example, t, explain });
    expect(plain.message).toBe('status.corrupt {"reason":"English"}');
  });
});

describe('startState defaults', () => {
  it('opens the default view and car when nothing is saved, or the save is unreadable', () => {
    for (const saved of [{ status: 'empty' }, { status: 'corrupt', reason: 'x' }]) {
      const s = startState({ hash: '', saved: /** @type {any} */ (saved), example, t });
      expect(s.view).toEqual(DEFAULT_VIEW);
      expect(s.car).toEqual(createCar());
    }
  });

  it('keeps the default car when the saved one is not an object', () => {
    for (const car of ['fast', 5, null, true]) {
      const saved = { status: 'ok', doc: savedDoc, view: DEFAULT_VIEW, extra: { car } };
      expect(startState({ hash: '', saved: /** @type {any} */ (saved), example, t }).car).toEqual(createCar());
    }
  });
});
