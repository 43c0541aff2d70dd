// ui/download.js: a file handed to the browser to download (a scene, a picture, an SVG figure).

// A file for the browser to download: `name`, of `blob`'s bytes.
export function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
