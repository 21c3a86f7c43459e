// @vitest-environment jsdom
import { describe, expect, it, vi } from 'vitest';
import { UserError } from '../../src/state/userError.js';
import { createGuard } from '../../src/ui/guard.js';
import { createStatus } from '../../src/ui/status.js';

const t = (/** @type {string} */ key, /** @type {Record<string, unknown>} */ vars = {}) => `${key}${JSON.stringify(vars)}`;

describe('createGuard with the status line', () => {
  it('says a refusal, and takes it down when a later edit goes through, not another message', () => {
    const line = document.createElement('p');
    const notify = createStatus(line, window);
    const requestFrame = vi.fn();
    const { guarded, refused } = createGuard(notify, t, requestFrame);
    guarded(() => {
      throw new UserError('position.noNumber', { point: 0, axis: 'x' }, 'no number');
    });
    expect(line.textContent).toContain('status.refused');
    expect(requestFrame).toHaveBeenCalledTimes(1);
    guarded(() => {});
    expect(line.textContent).toBe('');
    // Another message shown since is left alone by a good edit.
    refused(new Error('boom'));
    notify('Opened a shared path');
    guarded(() => {});
    expect(line.textContent).toBe('Opened a shared path');
  });
});
