import { describe, expect, it } from 'vitest';
import { MESSAGES, pickLanguage, translator } from '../../src/ui/i18n.js';

describe('i18n', () => {
  it('has every key in both languages', () => {
    expect(Object.keys(MESSAGES.zh).sort()).toEqual(Object.keys(MESSAGES.en).sort());
  });
  it('picks ?lang= first, then the saved choice, then the browser', () => {
    expect(pickLanguage('?lang=zh', ['en-US'], 'en')).toBe('zh');
    expect(pickLanguage('', ['en-US'], 'zh')).toBe('zh');
    expect(pickLanguage('', ['zh-CN', 'en'], null)).toBe('zh');
    expect(pickLanguage('', ['fr-FR'], null)).toBe('en');
  });
  it('fills placeholders', () => {
    expect(translator('en')('legend.tension', { tension: '0.25' })).toBe('τ = 0.25');
  });
});
