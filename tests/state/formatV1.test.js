import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, deserialize } from '../../src/state/document.js';
import { decodeShare } from '../../src/state/share.js';
import { createStorage, STORAGE_KEY } from '../../src/state/storage.js';

// Made by the app at commit ffd6515 (format version 1), before version 2 existed: a JSON
// export, an autosave and a share link of the same work, and what getState() said of it.
const fixture = (name) => readFileSync(new URL(`../fixtures/v1/${name}`, import.meta.url), 'utf8').trim();
const then = JSON.parse(fixture('state.json'));
const docThen = {
  points: then.points,
  tension: then.tension,
  grain: then.grain,
  closed: then.closed,
  ends: then.ends,
  alpha: then.alpha,
};

describe('version 1 work opens unchanged', () => {
  it('a JSON export', () => {
    const { doc, view } = deserialize(JSON.parse(fixture('export.json')));
    expect(doc).toEqual(docThen);
    expect(view).toEqual({ ...DEFAULT_VIEW, ...then.view });
    expect(view.showNumbers).toBe(false);
  });

  it('an autosave, with its car settings', () => {
    const data = new Map([[STORAGE_KEY, fixture('autosave.json')]]);
    const storage = createStorage(() => /** @type {any} */ ({ getItem: (k) => data.get(k) ?? null, setItem() {} }));
    const loaded = storage.load();
    expect(loaded.status).toBe('ok');
    if (loaded.status !== 'ok') return;
    expect(loaded.doc).toEqual(docThen);
    expect(loaded.view).toEqual({ ...DEFAULT_VIEW, ...then.view });
    expect(loaded.extra.car).toEqual({ speed: 350, loop: 'pingpong', mode: 'arc', size: 60 });
  });

  it('a share link', () => {
    expect(decodeShare(fixture('share-link.txt'))).toEqual(docThen);
  });

  it('a file from a newer version is refused, saying so', () => {
    const newer = { ...JSON.parse(fixture('export.json')), version: 3 };
    expect(() => deserialize(newer)).toThrow('made by a newer version of the app: unsupported version 3');
  });
});
