import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, deserialize, VERSION } from '../../src/state/document.js';
import { decodeShare } from '../../src/state/share.js';
import { createStorage, STORAGE_KEY } from '../../src/state/storage.js';

// Work made by older apps (see each folder's README): a JSON export, an autosave and a share
// link of the same work, and what getState() said of it then. Each opens as it was, as the
// Cardinal curve (the only family before version 3; version 3's points keep their own τ) and
// with no camera (version 4).
describe.each([
  ['v1', { speed: 350, loop: 'pingpong', mode: 'arc', size: 60 }],
  ['v2', { speed: 420, loop: 'once', mode: 'arc', size: 52 }],
  ['v3', { speed: 300, loop: 'pingpong', mode: 'arc', size: 48 }],
])('version %s work opens unchanged', (version, car) => {
  const fixture = (name) => readFileSync(new URL(`../fixtures/${version}/${name}`, import.meta.url), 'utf8').trim();
  const then = JSON.parse(fixture('state.json'));
  const docThen = {
    points: then.points,
    curve: 'cardinal',
    tension: then.tension,
    grain: then.grain,
    closed: then.closed,
    ends: then.ends,
    alpha: then.alpha,
  };

  it('a JSON export', () => {
    const { doc, view } = deserialize(JSON.parse(fixture('export.json')));
    expect(doc).toEqual(docThen);
    expect(view).toEqual({ ...DEFAULT_VIEW, ...then.view });
    expect(view.showNumbers).toBe(version !== 'v1');
    // No camera before version 4: the editor shows the world as the canvas was, or fits it.
    expect(view.camera).toBeNull();
  });

  it('an autosave, with its car settings', () => {
    const data = new Map([[STORAGE_KEY, fixture('autosave.json')]]);
    const storage = createStorage(() => /** @type {any} */ ({ getItem: (k) => data.get(k) ?? null, setItem() {} }));
    const loaded = storage.load();
    expect(loaded.status).toBe('ok');
    if (loaded.status !== 'ok') return;
    expect(loaded.doc).toEqual(docThen);
    expect(loaded.view).toEqual({ ...DEFAULT_VIEW, ...then.view });
    expect(loaded.extra.car).toEqual(car);
  });

  it('a share link', () => {
    expect(decodeShare(fixture('share-link.txt'))).toEqual(docThen);
  });

  it('a file from a newer version than this app is refused, saying so', () => {
    const newer = { ...JSON.parse(fixture('export.json')), version: VERSION + 1 };
    expect(() => deserialize(newer)).toThrow(`made by a newer version of the app: unsupported version ${VERSION + 1}`);
  });
});
