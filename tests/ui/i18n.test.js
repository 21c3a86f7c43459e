import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { MESSAGES, pickLanguage, translator } from '../../src/ui/i18n.js';

describe('i18n', () => {
  it('has every key in both languages', () => {
    expect(Object.keys(MESSAGES.zh).sort()).toEqual(Object.keys(MESSAGES.en).sort());
  });
  it("has every key the code asks for by name (t('…'), and the rows of the control tables)", () => {
    const root = new URL('../../src/', import.meta.url).pathname;
    const files = readdirSync(root, { recursive: true }).filter((f) => String(f).endsWith('.js'));
    const asked = new Set();
    for (const file of files) {
      const text = readFileSync(join(root, String(file)), 'utf8');
      for (const m of text.matchAll(/\bt\(\s*'([^']+)'/g)) asked.add(m[1]);
      for (const m of text.matchAll(/(?:label|hint|help|disabledHint): '([a-z][\w.]+)'/g)) asked.add(m[1]);
    }
    expect(asked.size).toBeGreaterThan(40);
    const missing = [...asked].filter((key) => !(key in MESSAGES.en));
    expect(missing).toEqual([]);
  });
  it('has an English and a Chinese text for every error code the code can throw', () => {
    const root = new URL('../../src/', import.meta.url).pathname;
    const codes = new Set();
    for (const file of readdirSync(root, { recursive: true }).filter((f) => String(f).endsWith('.js'))) {
      const text = readFileSync(join(root, String(file)), 'utf8');
      for (const m of text.matchAll(/new UserError\(\s*(?:[\w.]+\s*\?\s*)?'([\w.]+)'(?:\s*:\s*'([\w.]+)')?/g)) {
        codes.add(m[1]);
        if (m[2]) codes.add(m[2]);
      }
      for (const m of text.matchAll(/code: '(storage\.\w+)'/g)) codes.add(m[1]);
    }
    expect(codes.size).toBeGreaterThan(30);
    for (const code of codes) {
      expect(MESSAGES.en, code).toHaveProperty([`error.${code}`]);
      expect(MESSAGES.zh, code).toHaveProperty([`error.${code}`]);
      // a Chinese text that is not simply the English one
      expect(/[\u4e00-\u9fff]/.test(MESSAGES.zh[`error.${code}`]), code).toBe(true);
    }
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
