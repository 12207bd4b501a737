// Gets a game log out of its bytes in the browser: base64 (as the page carries it), gzip (through
// the browser's own DecompressionStream) and the reader, chunk by chunk, reporting progress and
// letting the page repaint in between.

import { RcgReader, estimateFrames } from './reader.js';

const BASE64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

// Uint8Array.fromBase64 where the browser has it (native and fast; it skips the line breaks).
export function base64ToBytes(text) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text.trim());
  return decodeBase64(text);
}

export function decodeBase64(text) {
  const table = new Uint8Array(128).fill(255);
  for (let i = 0; i < BASE64.length; i++) table[BASE64.charCodeAt(i)] = i;
  const clean = text.replace(/[^A-Za-z0-9+/]/g, '');
  const out = new Uint8Array(Math.floor((clean.length * 3) / 4));
  let o = 0;
  let i = 0;
  for (; i + 3 < clean.length; i += 4) {
    const n = (table[clean.charCodeAt(i)] << 18) | (table[clean.charCodeAt(i + 1)] << 12) |
      (table[clean.charCodeAt(i + 2)] << 6) | table[clean.charCodeAt(i + 3)];
    out[o++] = n >> 16;
    out[o++] = (n >> 8) & 255;
    out[o++] = n & 255;
  }
  const rest = clean.length - i;
  if (rest >= 2) {
    const n = (table[clean.charCodeAt(i)] << 18) | (table[clean.charCodeAt(i + 1)] << 12) |
      (rest === 3 ? table[clean.charCodeAt(i + 2)] << 6 : 0);
    out[o++] = n >> 16;
    if (rest === 3) out[o++] = (n >> 8) & 255;
  }
  return out.subarray(0, o);
}

export function isGzip(bytes) {
  return bytes.length >= 2 && bytes[0] === 0x1f && bytes[1] === 0x8b;
}

const pause = () => new Promise((resolve) => setTimeout(resolve, 0));
const CHUNK = 1 << 18;

// Reads the log; onProgress(share 0..1) is called as the bytes are consumed. Resolves to the
// reader's result ({model, error, warning, stopped}).
export async function readGameBytes(bytes, onProgress = () => {}) {
  const gzip = isGzip(bytes);
  const reader = new RcgReader({ expectedFrames: estimateFrames(bytes.length * (gzip ? 9 : 1)) });
  let lastPause = performance.now();
  const feed = async (chunk) => {
    reader.push(chunk);
    if (performance.now() - lastPause > 40) {
      await pause();
      lastPause = performance.now();
    }
  };
  if (!gzip) {
    for (let at = 0; at < bytes.length && !reader.stopped && !reader.failed; at += CHUNK) {
      await feed(bytes.subarray(at, at + CHUNK));
      onProgress(Math.min(1, (at + CHUNK) / bytes.length));
    }
    return reader.finish();
  }
  const { endedEarly } = await gunzipInto(bytes, feed, () => reader.stopped || reader.failed, onProgress);
  return reader.finish(endedEarly);
}

const damaged = (error) => `the compressed data is cut short or damaged (${error?.message || error})`;
const DRAINED = Symbol('drained');

// Inflates `bytes` into feed(chunk). The writer is closed only once every output chunk was read:
// closing a cut stream errors it, and an errored stream drops the chunks still queued, which would
// lose the end of what a cut log holds. Each write resolves only after its input was inflated and
// its output queued, so once all writes are done, an empty queue means everything was read.
async function gunzipInto(bytes, feed, stop, onProgress) {
  const stream = new DecompressionStream('gzip');
  const writer = stream.writable.getWriter();
  const output = stream.readable.getReader();
  let endedEarly = null;
  const writing = (async () => {
    for (let at = 0; at < bytes.length; at += CHUNK) {
      await writer.write(bytes.subarray(at, at + CHUNK));
      onProgress(Math.min(1, (at + CHUNK) / bytes.length));
    }
  })().then(() => DRAINED, (error) => {
    endedEarly = damaged(error);
    return DRAINED;
  });
  let next = output.read();
  let writesDone = false;
  for (;;) {
    let chunk;
    try {
      chunk = writesDone
        ? await Promise.race([next, new Promise((resolve) => setTimeout(() => resolve(DRAINED), 0))])
        : await Promise.race([next, writing]);
    } catch (error) {
      endedEarly = endedEarly ?? damaged(error);
      return { endedEarly };
    }
    if (chunk === DRAINED) {
      if (writesDone) break;
      writesDone = true;
      continue;
    }
    if (chunk.done) return { endedEarly };
    next = output.read();
    await feed(chunk.value);
    if (stop()) {
      output.cancel().catch(() => {});
      return { endedEarly };
    }
  }
  if (endedEarly) return { endedEarly };
  try {
    await writer.close(); // checks the end of the data (a cut stream fails here)
    for (let chunk = await next; !chunk.done; chunk = await output.read()) await feed(chunk.value);
  } catch (error) {
    endedEarly = damaged(error);
  }
  return { endedEarly };
}
