import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { encodeShare } from '../../src/state/share.js';
import { startState } from '../../src/state/startState.js';

const t = (key, vars) => `${key}${vars ? ' ' + JSON.stringify(vars) : ''}`;
const example = () =>
  makeDoc([
    { x: 1, y: 1 },
    { x: 2, y: 2 },
  ]);
const savedDoc = makeDoc(
  [
    { x: 5, y: 5 },
    { x: 9, y: 9 },
  ],
  { tension: 0.2 },
);
const ok = { status: 'ok', doc: savedDoc, view: { ...DEFAULT_VIEW, showSamples: true }, extra: { car: { speed: 450 } } };

describe('startState', () => {
  it('opens the saved work, then the example; a share link comes apart, to be opened over the saved work', () => {
    const linked = makeDoc([
      { x: 7, y: 8 },
      { x: 70, y: 80 },
    ]);
    expect(startState({ hash: encodeShare(linked), saved: ok, example, t })).toMatchObject({
      doc: savedDoc,
      incoming: linked,
      fromLink: true,
      message: '',
    });
    // With nothing saved, the link's path is the start itself: there is nothing to keep.
    expect(startState({ hash: encodeShare(linked), saved: { status: 'empty' }, example, t })).toMatchObject({
      doc: linked,
      incoming: null,
      fromLink: true,
      message: 'work.link',
    });
    const restored = startState({ hash: '', saved: ok, example, t });
    expect(restored).toMatchObject({ doc: savedDoc, message: 'status.restored', incoming: null, fromLink: false });
    expect(restored.view.showSamples).toBe(true);
    expect(restored.car.speed).toBe(450);
    expect(startState({ hash: '', saved: { status: 'empty' }, example, t })).toMatchObject({ doc: example(), message: '' });
  });

  it('passes over a damaged link or corrupt storage with a message', () => {
    const bad = startState({ hash: '#path=@@', saved: ok, example, t });
    expect(bad.doc).toEqual(savedDoc);
    expect(bad.message).toContain('status.badLink');
    expect(bad).toMatchObject({ incoming: null, fromLink: true });
    const corrupt = startState({ hash: '', saved: { status: 'corrupt', reason: 'not valid JSON' }, example, t });
    expect(corrupt).toMatchObject({ doc: example(), message: 'status.corrupt {"reason":"not valid JSON"}' });
    const linked = makeDoc([
      { x: 1, y: 2 },
      { x: 3, y: 4 },
    ]);
    const both = startState({ hash: encodeShare(linked), saved: { status: 'corrupt', reason: 'x' }, example, t });
    expect(both).toMatchObject({ doc: linked, message: 'work.link — status.corruptKept {"reason":"x"}' });
  });

  it('ignores bad saved car settings', () => {
    const s = startState({ hash: '', saved: { ...ok, extra: { car: { speed: -5 } } }, example, t });
    expect(s.car.speed).toBe(200);
  });
});
