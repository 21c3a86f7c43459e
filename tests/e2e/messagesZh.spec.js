import { expect, nextFrame, openApp, test } from './fixtures.js';

/** No English sentence: no run of three or more English words (code words like points[1].x are fine). */
const english = /\b[a-zA-Z]{2,}\s+[a-zA-Z]{2,}\s+[a-zA-Z]{2,}\b/;

/** @param {import('@playwright/test').Page} page @param {string} chinese */
async function saysInChinese(page, chinese) {
  const status = page.locator('#status');
  await expect(status).toContainText(chinese);
  const text = (await status.textContent()) ?? '';
  expect(text, text).not.toMatch(english);
}

test.describe('every refusal the UI shows is in Chinese with ?lang=zh', () => {
  test('a bad import and a PNG renamed .json', async ({ page }) => {
    await openApp(page, '?lang=zh');
    await page.locator('#import-file').setInputFiles({
      name: 'bad.json',
      mimeType: 'application/json',
      buffer: Buffer.from('{"format":"cardinal-path-studio","version":1,"points":[{"x":1,"y":2},{"x":"NaN","y":3}]}'),
    });
    await saysInChinese(page, '导入失败：points[1].x 不是有限数（得到的是 "NaN"）');
    const png = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0]);
    await page.locator('#import-file').setInputFiles({ name: 'p.json', mimeType: 'application/json', buffer: png });
    await saysInChinese(page, '这是一张 PNG 图片，不是 JSON 文件');
    await page
      .locator('#import-file')
      .setInputFiles({ name: 'x.json', mimeType: 'application/json', buffer: Buffer.from('{oops') });
    await saysInChinese(page, '文件不是有效的 JSON');
  });

  test('a damaged link', async ({ page }) => {
    await openApp(page, '?lang=zh#path=@@@');
    await saysInChinese(page, '无法读取链接：链接已损坏（数据无效）。已忽略，当前工作未改变。');
  });

  test('a limit', async ({ page }) => {
    await openApp(page, '?lang=zh');
    await page.evaluate(() =>
      /** @type {any} */ (window).cardinal.setState({
        points: Array.from({ length: 15000 }, (_, i) => ({ x: i % 900, y: 10 + (i % 13) })),
      }),
    );
    await nextFrame(page);
    await page.locator('#ctl-grain').fill('100');
    await saysInChinese(page, '未执行：15000 个控制点在插值密度 100 下产生');
  });

  test('a point’s own τ out of range, and a newer link', async ({ page }) => {
    await openApp(page, '?lang=zh');
    await page.locator('#stage').focus();
    await page.keyboard.press('Home');
    await page.keyboard.press(']');
    await nextFrame(page);
    await page.locator('#ctl-knot-tension-number').fill('3');
    await page.locator('#ctl-knot-tension-number').press('Enter');
    await saysInChinese(page, 'p₁ 的张力 τ 必须在 [0, 1] 内，得到的是 3');
    const newer = Buffer.from(JSON.stringify({ v: 9, p: [0, 0, 10, 10] })).toString('base64url');
    await page.goto(`/?lang=zh#path=${newer}`);
    await page.waitForFunction(() => 'cardinal' in window);
    await nextFrame(page);
    await saysInChinese(page, '该链接由更新版本的应用制作');
  });

  test('the storage full', async ({ page }) => {
    await page.addInitScript(() => {
      Storage.prototype.setItem = function () {
        throw new DOMException('full', 'QuotaExceededError');
      };
    });
    await openApp(page, '?lang=zh');
    await page.locator('#ctl-tension').fill('0.1');
    await page.clock.runFor(1000);
    await saysInChinese(page, '无法保存（存储空间已满）');
  });
});
