// SPDX-License-Identifier: Apache-2.0
// The Web Worker behind ddcodec.js: owns the WebAssembly decoder, so the sparse solve and the
// synthesis of frames never block the page. Messages (each answered with the same id):
//   {id, op: 'open', bytes: ArrayBuffer}  -> {id, ok, info} | {id, ok: false, error}
//   {id, op: 'frames', first, count}      -> {id, ok, positions: Float32Array (count x V x 3)}
// A stream is opened once per worker.
'use strict';
importScripts('ddcodec-wasm.js');

let modulePromise = null;
let decoder = null;

// The module, compiled once per worker. The binary is fetched here rather than by Emscripten's
// loader so that a missing or unreadable file is reported as such (the loader would go on to
// compile an HTTP error page and report a CompileError).
async function loadWasm() {
  const url = new URL('ddcodec-wasm.wasm', self.location.href).href;
  let response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw new Error('cannot fetch ' + url + ': ' + (e instanceof Error ? e.message : e));
  }
  if (!response.ok) {
    throw new Error('cannot fetch ' + url + ': HTTP ' + response.status + ' ' + response.statusText);
  }
  const wasmBinary = await response.arrayBuffer();
  return createDDCodecWasm({wasmBinary});
}

function wasmModule() {
  if (modulePromise === null) modulePromise = loadWasm();
  return modulePromise;
}

async function open(bytes) {
  const wasm = await wasmModule();
  const data = new Uint8Array(bytes);
  const started = performance.now();
  const address = wasm._malloc(Math.max(data.length, 1));
  if (address === 0) throw new Error('out of memory copying ' + data.length + ' bytes');
  let error;
  try {
    wasm.HEAPU8.set(data, address);
    decoder = new wasm.Decoder();
    error = decoder.open(address, data.length);
  } finally {
    wasm._free(address);
  }
  if (error !== '') {
    decoder.delete();
    decoder = null;
    throw new Error(error);
  }
  return {
    numFrames: decoder.numFrames(),
    numVertices: decoder.numVertices(),
    numTriangles: decoder.numTriangles(),
    formatVersion: decoder.formatVersion(),
    basisSize: decoder.basisSize(),
    laplacian: decoder.laplacian(),
    order: decoder.order(),
    frameNames: decoder.frameNames(),
    frameTimes: decoder.frameTimes().slice(),  // a copy out of the wasm heap
    indices: decoder.indices().slice(),  // a copy out of the wasm heap
    streamBytes: data.length,
    openMs: performance.now() - started,
  };
}

function frames(first, count) {
  if (decoder === null) throw new Error('no stream is open');
  const numFrames = decoder.numFrames();
  if (!Number.isInteger(first) || !Number.isInteger(count) || count < 1 || first < 0 ||
      first + count > numFrames) {
    throw new Error('frames [' + first + ', ' + (first + count) + ') are outside the stream\'s ' +
                    numFrames + ' frames');
  }
  const frameFloats = 3 * decoder.numVertices();
  const positions = new Float32Array(count * frameFloats);
  for (let f = 0; f < count; ++f) {
    const error = decoder.frame(first + f);
    if (error !== '') throw new Error(error);
    positions.set(decoder.positions(), f * frameFloats);
  }
  return positions;
}

self.onmessage = async (event) => {
  const {id, op} = event.data;
  try {
    if (op === 'open') {
      if (decoder !== null) throw new Error('this worker has a stream open already');
      const info = await open(event.data.bytes);
      self.postMessage({id, ok: true, info}, [info.indices.buffer]);
    } else if (op === 'frames') {
      const positions = frames(event.data.first, event.data.count);
      self.postMessage({id, ok: true, positions}, [positions.buffer]);
    } else {
      throw new Error('unknown operation ' + op);
    }
  } catch (e) {
    self.postMessage({id, ok: false, error: e instanceof Error ? e.message : String(e)});
  }
};
