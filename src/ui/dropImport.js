/**
 * A file dropped on the canvas is imported (the first file, when several are dropped).
 * @param {HTMLCanvasElement} canvas
 * @param {(file: File) => void} importFile
 */
export function attachDropImport(canvas, importFile) {
  canvas.addEventListener('dragover', (e) => e.preventDefault());
  canvas.addEventListener('drop', (e) => {
    e.preventDefault();
    const file = e.dataTransfer?.files?.[0];
    if (file) importFile(file);
  });
}
