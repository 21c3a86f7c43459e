import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { canvasDescriptionText } from '../../src/ui/canvasDescription.js';
import { translator } from '../../src/ui/i18n.js';

const points = [
  { x: 0, y: 0 },
  { x: 100, y: 50 },
];

describe('canvasDescriptionText', () => {
  it('names the family the canvas draws, in both languages', () => {
    expect(canvasDescriptionText(translator('en'), makeDoc(points))).toMatch(/^Cardinal spline with 2 control points, /);
    expect(canvasDescriptionText(translator('en'), makeDoc(points, { curve: 'b-spline' }))).toMatch(/^Uniform B-spline with 2 /);
    expect(canvasDescriptionText(translator('zh'), makeDoc(points, { curve: 'kochanek-bartels' }))).toMatch(
      /^Kochanek–Bartels 样条：2 个控制点/,
    );
  });
});
