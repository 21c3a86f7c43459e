// Tests added after mutation testing (npm run mutate): what a UserError carries.
import { describe, expect, it } from 'vitest';
import { UserError } from '../../src/state/userError.js';

describe('UserError', () => {
  it('is an Error named UserError, with its code, its English message and a frozen copy of its parameters', () => {
    const params = { where: 'points[3].y', limit: 5 };
    const e = new UserError('coord.outOfRange', params, 'points[3].y is 9, outside ±5');
    expect(e).toBeInstanceOf(Error);
    expect(e.name).toBe('UserError');
    expect(String(e)).toBe('UserError: points[3].y is 9, outside ±5');
    expect(e.code).toBe('coord.outOfRange');
    expect(e.params).toEqual(params);
    expect(e.params).not.toBe(params);
    expect(Object.isFrozen(e.params)).toBe(true);
    params.limit = 6;
    expect(e.params.limit).toBe(5);
  });
});
