import { describe, expect, it } from 'vitest';
import { checkCamera, readCamera } from '../../src/state/cameraSetting.js';
import { DEFAULT_VIEW, deserialize, serialize, validateView } from '../../src/state/document.js';
import { makeDoc } from '../../src/state/document.js';
import { errorText } from '../../src/ui/errorText.js';
import { MESSAGES } from '../../src/ui/i18n.js';
import { translator } from '../../src/ui/i18n.js';

describe('the camera as a view setting', () => {
  it('accepts a camera inside the ranges and returns a frozen copy', () => {
    const given = { x: -1e6, y: 1e6, zoom: 0.05, extra: 1 };
    const c = checkCamera(given);
    expect(c).toEqual({ x: -1e6, y: 1e6, zoom: 0.05 });
    expect(Object.isFrozen(c)).toBe(true);
    expect(checkCamera({ x: 0, y: 0, zoom: 50 }).zoom).toBe(50);
  });

  it.each([
    [null, 'camera must be {x, y, zoom}, got null'],
    [[1, 2, 3], 'camera must be {x, y, zoom}'],
    [{ x: 1, y: 2 }, 'camera.zoom must be a number, got nothing'],
    [{ x: '1', y: 2, zoom: 1 }, 'camera.x must be a number, got "1"'],
    [{ x: 1, y: NaN, zoom: 1 }, 'camera.y must be a number, got NaN'],
    [{ x: 1, y: 2, zoom: 90 }, 'camera.zoom must be in [0.05, 50], got 90'],
    [{ x: 1, y: 2, zoom: 0.01 }, 'camera.zoom must be in [0.05, 50], got 0.01'],
    [{ x: 2e6, y: 2, zoom: 1 }, 'camera.x must be in [-1000000, 1000000], got 2000000'],
  ])('refuses %j, saying which field and why', (value, message) => {
    expect(() => checkCamera(value)).toThrow(message);
  });

  it('says what is wrong in both languages, with the field by its name', () => {
    let err;
    try {
      checkCamera({ x: 1, y: 2, zoom: 90 });
    } catch (e) {
      err = e;
    }
    const en = errorText(translator('en'), err);
    const zh = errorText(translator('zh'), err);
    expect(en).toContain(MESSAGES.en['camera.zoom']);
    expect(en).toContain('90');
    expect(zh).toContain(MESSAGES.zh['camera.zoom']);
    expect(zh).not.toContain('must');
  });

  it('reads a damaged saved camera as none (display settings never refuse a file)', () => {
    expect(readCamera(undefined)).toBeNull();
    expect(readCamera({ x: 1, y: 2, zoom: 0 })).toBeNull();
    expect(readCamera({ x: 1, y: 2, zoom: 2 })).toEqual({ x: 1, y: 2, zoom: 2 });
    expect(validateView({ camera: 'far away' }).camera).toBeNull();
  });

  it('is saved with the work and read back (version 4)', () => {
    const doc = makeDoc([{ x: 1, y: 2 }]);
    const view = { ...DEFAULT_VIEW, camera: { x: 10, y: -20, zoom: 3.5 } };
    const saved = JSON.parse(JSON.stringify(serialize(doc, view)));
    expect(saved.version).toBeGreaterThanOrEqual(4);
    expect(saved.view.camera).toEqual({ x: 10, y: -20, zoom: 3.5 });
    expect(deserialize(saved).view.camera).toEqual({ x: 10, y: -20, zoom: 3.5 });
    expect(DEFAULT_VIEW.camera).toBeNull();
  });
});
