/**
 * Offers an export's file as a download.
 * @param {Document} page
 * @param {import('../export/formats.js').ExportFile} file
 */
export function download(page, file) {
  const url = URL.createObjectURL(file.bytes ?? new Blob([file.text ?? ''], { type: file.mime }));
  const a = page.createElement('a');
  a.href = url;
  a.download = file.filename ?? '';
  page.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
