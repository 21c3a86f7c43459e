import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { encodeShare } from '../../src/state/share.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';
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
const ok = { status: 'ok', doc: savedDoc, view: { ...DEFAULT_VIEW, showSamples: true }, extra: { car: { size: 60 } } };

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
    expect(restored.car.size).toBe(60);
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
    const s = startState({ hash: '', saved: { ...ok, extra: { car: { size: -5 } } }, example, t });
    expect(s.car.size).toBe(48);
  });

  it('keeps the speed of an autosave from before the timing (version 4) as the timing’s, and only then', () => {
    const old = (speed) => startState({ hash: '', saved: { ...ok, extra: { car: { speed } } }, example, t }).doc;
    expect(old(450).timing).toEqual({ ...DEFAULT_TIMING, speed: 450 });
    expect(old(450).points).toEqual(savedDoc.points);
    // A bad one falls back to the default, as a bad car setting does.
    expect(old(-5).timing).toBe(DEFAULT_TIMING);
    // Work with a timing of its own (version 5) keeps it, whatever the car said.
    const timed = makeDoc(savedDoc.points, { timing: { ...DEFAULT_TIMING, speed: 120 } });
    const opened = startState({ hash: '', saved: { ...ok, doc: timed, extra: { car: { speed: 450 } } }, example, t });
    expect(opened.doc.timing.speed).toBe(120);
  });
});
