/**
 * The car's picture (assets/car.svg, front towards +x), loading in the background: the car is
 * drawn once it has loaded.
 * @param {() => void} onLoad
 * @returns {HTMLImageElement}
 */
export function loadCarImage(onLoad) {
  const image = new Image();
  image.addEventListener('load', onLoad);
  image.src = new URL('../../assets/car.svg', import.meta.url).href;
  return image;
}
