import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, deserialize, VERSION } from '../../src/state/document.js';
import { decodeShare } from '../../src/state/share.js';
import { startState } from '../../src/state/startState.js';
import { createStorage, STORAGE_KEY } from '../../src/state/storage.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';

// Work made by older apps (see each folder's README): a JSON export, an autosave and a share
// link of the same work, and what getState() said of it then. Each opens as it was, as the
// Cardinal curve (the only family before version 3; version 3's points keep their own τ), with
// no camera before version 4 (version 4's is kept), at a constant speed before version 5 (the
// default one, or the autosave's car speed; version 5's timing is kept), and with Kochanek–
// Bartels' continuity and bias 0 before version 6.
describe.each([
  ['v1', { speed: 350, loop: 'pingpong', mode: 'arc', size: 60 }],
  ['v2', { speed: 420, loop: 'once', mode: 'arc', size: 52 }],
  ['v3', { speed: 300, loop: 'pingpong', mode: 'arc', size: 48 }],
  ['v4', { speed: 330, loop: 'pingpong', mode: 'arc', size: 56 }],
  ['v5', { loop: 'pingpong', mode: 'arc', size: 52 }],
])('version %s work opens unchanged', (version, car) => {
  const fixture = (name) => readFileSync(new URL(`../fixtures/${version}/${name}`, import.meta.url), 'utf8').trim();
  const then = JSON.parse(fixture('state.json'));
  const timed = version === 'v5';
  const docThen = {
    points: then.points,
    curve: then.curve ?? 'cardinal',
    tension: then.tension,
    continuity: 0,
    bias: 0,
    grain: then.grain,
    closed: then.closed,
    ends: then.ends,
    alpha: then.alpha,
    timing: timed ? then.timing : DEFAULT_TIMING,
  };

  it('a JSON export', () => {
    const { doc, view } = deserialize(JSON.parse(fixture('export.json')));
    expect(doc).toEqual(docThen);
    // getState() reports the camera apart from the view (version 4 on): it is checked below.
    expect(view).toEqual({ ...DEFAULT_VIEW, ...then.view, camera: then.camera ? view.camera : null });
    expect(view.showNumbers).toBe(version !== 'v1');
    // No camera before version 4: the editor shows the world as the canvas was, or fits it.
    if (version === 'v4') expect(view.camera).toEqual({ x: 520, y: 300, zoom: 1.25 });
    else if (version === 'v5') expect(view.camera).toEqual({ x: 600, y: 290, zoom: 0.8 });
    else expect(view.camera).toBeNull();
    // No timing before version 5: the very default object, so the opening can tell.
    if (timed)
      expect(doc.timing).toEqual({ ...DEFAULT_TIMING, kind: 'keys', speed: 260, easing: 'cubic-bezier(0.3, 0, 0.2, 1)' });
    else expect(doc.timing).toBe(DEFAULT_TIMING);
  });

  it('an autosave, with its car settings', () => {
    const data = new Map([[STORAGE_KEY, fixture('autosave.json')]]);
    const storage = createStorage(() => /** @type {any} */ ({ getItem: (k) => data.get(k) ?? null, setItem() {} }));
    const loaded = storage.load();
    expect(loaded.status).toBe('ok');
    if (loaded.status !== 'ok') return;
    expect(loaded.doc).toEqual(docThen);
    expect(loaded.view).toEqual({ ...DEFAULT_VIEW, ...then.view, camera: then.camera ? { ...then.camera } : null });
    expect(loaded.extra.car).toEqual(car);
    // The speed was the car's before version 5; opening the autosave makes it the timing's.
    const opened = startState({ hash: '', saved: loaded, example: () => loaded.doc, t: (k) => k });
    expect(opened.doc.timing).toEqual(timed ? then.timing : { ...DEFAULT_TIMING, speed: car.speed });
    expect(opened.doc.points).toEqual(docThen.points);
  });

  it('a share link', () => {
    expect(decodeShare(fixture('share-link.txt'))).toEqual(docThen);
  });

  it('a file from a newer version than this app is refused, saying so', () => {
    const newer = { ...JSON.parse(fixture('export.json')), version: VERSION + 1 };
    expect(() => deserialize(newer)).toThrow(`made by a newer version of the app: unsupported version ${VERSION + 1}`);
  });
});
