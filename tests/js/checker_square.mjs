// Measures the checker square of a rendered PNG in pixels: `node checker_square.mjs IMAGE.png`
// prints one JSON line {"square_px": S, "rows": R, "columns": C, "bbox": [x0, y0, x1, y1],
// "light_mean": L}. Along every row and every column the luminance is cut at the midpoint between the
// dark and light squares; consecutive crossings (sub-pixel, by linear interpolation) whose spacings
// stay within 25% of the median spacing form chains, and S is their total span over their total number
// of spacings (so one image's hundreds of squares average out the antialiased edges). bbox: the
// pixels that are dark or light squares (not background: grey, or white at 250 and above); light_mean: the mean
// luminance of the light squares' pixels.
import { readFileSync } from 'node:fs';
import { inflateSync } from 'node:zlib';

export function decodePng(bytes) {
  if (bytes.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG');
  let pos = 8, width = 0, height = 0, type = 0, depth = 0;
  const idat = [];
  while (pos < bytes.length) {
    const len = bytes.readUInt32BE(pos), kind = bytes.toString('ascii', pos + 4, pos + 8);
    const data = bytes.subarray(pos + 8, pos + 8 + len);
    if (kind === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4); depth = data[8]; type = data[9];
      if (data[12] !== 0) throw new Error('interlaced PNG');
    } else if (kind === 'IDAT') idat.push(data);
    pos += 12 + len;
  }
  const channels = { 0: 1, 2: 3, 4: 2, 6: 4 }[type];
  if (depth !== 8 || !channels) throw new Error(`unsupported PNG (depth ${depth}, colour type ${type})`);
  const raw = inflateSync(Buffer.concat(idat)), stride = width * channels;
  const px = new Uint8Array(height * stride);
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (stride + 1)], src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? px[y * stride + x - channels] : 0, b = y > 0 ? px[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? px[(y - 1) * stride + x - channels] : 0;
      let p = a + b - c, v = src[x];
      if (f === 1) v += a; else if (f === 2) v += b; else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) {
        const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      px[y * stride + x] = v & 255;
    }
  }
  const lum = new Float64Array(width * height);
  for (let i = 0; i < width * height; ++i) {
    const o = i * channels;
    lum[i] = channels >= 3 ? 0.2126 * px[o] + 0.7152 * px[o + 1] + 0.0722 * px[o + 2] : px[o];
  }
  return { width, height, lum };
}

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s.length ? s[s.length >> 1] : NaN; };

export function measure(img, dark = 90, light = 190, white = 250) {
  const { width, height, lum } = img;
  const cut = 0.5 * (dark + light);
  const lines = [];  // crossings along each row and column
  const crossings = (get, n) => {
    const out = [];
    for (let i = 0; i + 1 < n; ++i) {
      const a = get(i), b = get(i + 1);
      // a crossing between two pixels that lie on squares (dark or light), not on the background
      const sq = (v) => v < dark || (v > light && v < white);
      if ((a - cut) * (b - cut) < 0) {
        const j0 = Math.max(0, i - 3), j1 = Math.min(n - 1, i + 4);
        if (sq(get(j0)) && sq(get(j1))) out.push(i + (cut - a) / (b - a));
      }
    }
    return out;
  };
  for (let y = 0; y < height; ++y) lines.push(crossings((x) => lum[y * width + x], width));
  const rows = lines.length;
  for (let x = 0; x < width; ++x) lines.push(crossings((y) => lum[y * width + x], height));
  const spacings = lines.flatMap((c) => c.slice(1).map((v, i) => v - c[i]));
  const m = median(spacings);
  let span = 0, count = 0;
  for (const c of lines) {
    let start = 0;
    for (let i = 1; i <= c.length; ++i) {
      const ok = i < c.length && Math.abs(c[i] - c[i - 1] - m) < 0.25 * m;
      if (!ok) {
        if (i - 1 - start >= 3) { span += c[i - 1] - c[start]; count += i - 1 - start; }
        start = i;
      }
    }
  }
  let x0 = width, y0 = height, x1 = -1, y1 = -1, lsum = 0, ln = 0;
  for (let y = 0; y < height; ++y)
    for (let x = 0; x < width; ++x) {
      const v = lum[y * width + x];
      if (v < dark || (v > light && v < white)) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
      if (v > light && v < white) { lsum += v; ++ln; }
    }
  return { square_px: span / count, chains_spacings: count, rows, columns: width, bbox: [x0, y0, x1, y1],
           light_mean: lsum / Math.max(ln, 1) };
}

if (process.argv[1] && process.argv[1].endsWith('checker_square.mjs')) {
  const img = decodePng(readFileSync(process.argv[2]));
  console.log(JSON.stringify(measure(img)));
}
