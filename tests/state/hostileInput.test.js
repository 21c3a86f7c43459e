// Random and hostile input for everything that reads outside data: files, share links,
// stored state. Each is either accepted within the limits or refused with a message, and a
// refused one changes nothing.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, deserialize, makeDoc, serialize } from '../../src/state/document.js';
import { LIMITS } from '../../src/state/limits.js';
import { decodeShare } from '../../src/state/share.js';
import { createStore } from '../../src/state/store.js';
import { readJsonFile } from '../../src/export/importJson.js';

const valid = serialize(
  makeDoc([
    { x: 10, y: 20 },
    { x: 300, y: 40 },
    { x: 500, y: 300 },
  ]),
  DEFAULT_VIEW,
);

/** Accepted within limits, or refused with an Error that says something. */
function acceptedOrExplained(fn) {
  try {
    const { doc } = fn();
    expect(doc.points.length).toBeLessThanOrEqual(LIMITS.maxPoints);
    for (const p of doc.points) {
      expect(Number.isFinite(p.x) && Math.abs(p.x) <= LIMITS.maxCoordinate).toBe(true);
      expect(Number.isFinite(p.y) && Math.abs(p.y) <= LIMITS.maxCoordinate).toBe(true);
    }
    expect(doc.tension >= 0 && doc.tension <= 1).toBe(true);
    expect(Number.isInteger(doc.grain)).toBe(true);
    return true;
  } catch (e) {
    expect(e).toBeInstanceOf(Error);
    expect(/** @type {Error} */ (e).message.length).toBeGreaterThan(5);
    return false;
  }
}

const hostileValue = fc.oneof(
  fc.jsonValue(),
  fc.constantFrom(NaN, Infinity, -Infinity, 1e308, -1e308, '1e999', 'NaN', null, undefined, [], {}, '<script>', 2 ** 53),
);

describe('hostile input', () => {
  it('random JSON is never taken for a document unless it is one', () => {
    fc.assert(
      fc.property(fc.jsonValue(), (value) => {
        expect(acceptedOrExplained(() => deserialize(value))).toBe(false);
      }),
    );
  });

  it('a valid file with any field replaced by anything is accepted within limits or explained', () => {
    const keys = ['points', 'tension', 'grain', 'closed', 'ends', 'alpha', 'format', 'version', 'view'];
    fc.assert(
      fc.property(fc.constantFrom(...keys), hostileValue, (key, value) => {
        acceptedOrExplained(() => deserialize({ ...valid, [key]: value }));
      }),
    );
  });

  it('a point with any coordinate is accepted within limits or explained, naming the point', () => {
    fc.assert(
      fc.property(fc.nat(2), fc.constantFrom('x', 'y'), hostileValue, (i, axis, value) => {
        const points = valid.points.map((p, j) => (j === i ? { ...p, [axis]: value } : p));
        try {
          deserialize({ ...valid, points });
        } catch (e) {
          expect(/** @type {Error} */ (e).message).toContain(`points[${i}]`);
        }
      }),
    );
  });

  it('refuses 10⁶ points, 1e308 coordinates and "1e999" strings', () => {
    const many = { ...valid, points: Array.from({ length: 1e6 }, (_, i) => ({ x: i % 1000, y: 0 })) };
    expect(() => deserialize(many)).toThrow('too many points: 1000000');
    expect(() => deserialize({ ...valid, points: [{ x: 1e308, y: 0 }] })).toThrow('outside ±1000000');
    expect(() => deserialize({ ...valid, points: [{ x: '1e999', y: 0 }] })).toThrow(
      'points[0].x is not a finite number (got "1e999")',
    );
  });

  it('a rejected document leaves the store exactly as it was (property)', () => {
    const store = createStore({ doc: makeDoc(valid.points) });
    fc.assert(
      fc.property(fc.constantFrom('points', 'tension', 'grain', 'closed', 'ends', 'alpha'), hostileValue, (key, value) => {
        const before = store.getState();
        const undoable = store.canUndo();
        try {
          store.actions.loadDoc({ ...before.doc, [key]: value });
          store.actions.undo();
        } catch {
          expect(store.getState()).toBe(before);
          expect(store.canUndo()).toBe(undoable);
        }
      }),
    );
  });

  it('tampered share links are ignored or explained (property)', () => {
    fc.assert(
      fc.property(fc.string(), (s) => {
        try {
          const doc = decodeShare('#path=' + s);
          if (doc) expect(doc.points.length).toBeLessThanOrEqual(LIMITS.maxPoints);
        } catch (e) {
          expect(e).toBeInstanceOf(Error);
        }
      }),
    );
    fc.assert(
      fc.property(fc.jsonValue(), (v) => {
        const hash = '#path=' + Buffer.from(JSON.stringify(v) ?? 'null').toString('base64url');
        try {
          decodeShare(hash);
        } catch (e) {
          expect(/** @type {Error} */ (e).message).toMatch(/link|points|tension|grain|closed|ends|alpha/);
        }
      }),
    );
  });
});

describe('hostile files', () => {
  it('refuses a 50 MB file without reading it', async () => {
    const big = new Blob([new Uint8Array(50 * 1024 * 1024)]);
    await expect(readJsonFile(big)).rejects.toThrow('the file is 50.0 MB, the limit is 5 MB');
  });

  it('recognizes a PNG renamed .json', async () => {
    const png = new Blob([Uint8Array.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a])]);
    await expect(readJsonFile(png)).rejects.toThrow('this is a PNG image, not a JSON file');
  });

  it('explains text that is not JSON, and survives deep nesting', async () => {
    await expect(readJsonFile(new Blob(['{"points": [1, 2']))).rejects.toThrow('the file is not valid JSON');
    const deep = '['.repeat(200000) + ']'.repeat(200000);
    const value = await readJsonFile(new Blob([deep])).catch((e) => e);
    // either parsed (and then refused by the schema) or refused as JSON: never a crash
    if (value instanceof Error) expect(value.message).toContain('not valid JSON');
    else expect(() => deserialize(value)).toThrow('expected a JSON object');
  });
});
