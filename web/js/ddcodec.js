// SPDX-License-Identifier: Apache-2.0
// ddcodec in the browser: opens a .ddm stream in a Web Worker (ddcodec-worker.js, which runs the
// WebAssembly decoder) and synthesizes its frames on demand.
//
//   import {DDCodec} from './ddcodec.js';
//   const anim = await DDCodec.open(arrayBuffer);   // parse, validate, solve: once
//   anim.numFrames, anim.numVertices, anim.indices (Uint32Array, 3 per triangle)
//   const xyz = await anim.frame(i);                // Float32Array, V x 3
//   anim.close();                                   // ends the worker
//
// open() rejects with an Error naming the problem for a stream the decoder refuses (truncated,
// corrupt, unsupported version, over the limits); it never leaves a worker behind then.
// The caller's buffer is copied, not transferred: it stays usable.

const workerUrl = new URL('./ddcodec-worker.js', import.meta.url);

class Animation {
  constructor(worker, info) {
    this._worker = worker;
    this._pending = worker.pending;
    this.numFrames = info.numFrames;
    this.numVertices = info.numVertices;
    this.numTriangles = info.numTriangles;
    this.indices = info.indices;
    this.frameNames = info.frameNames;
    // When each frame is shown, in seconds (a Float64Array; empty when the stream stores none).
    this.frameTimes = info.frameTimes;
    this.formatVersion = info.formatVersion;
    this.basisSize = info.basisSize;
    this.laplacian = info.laplacian;
    this.order = info.order;
    this.streamBytes = info.streamBytes;
    // Bits per frame and vertex, the codec's rate measure.
    this.bitsPerFrameVertex = 8 * info.streamBytes / (info.numFrames * info.numVertices);
    // Milliseconds the worker took to parse and solve the stream (not counting loading wasm).
    this.openMs = info.openMs;
  }

  // Frame i's positions, V x 3 floats.
  frame(i) {
    return this.frames(i, 1);
  }

  // Frames [first, first + count), frame-major: count x V x 3 floats.
  frames(first, count) {
    return this._worker.request({op: 'frames', first, count}).then((reply) => reply.positions);
  }

  close() {
    this._worker.terminate();
  }
}

// A worker with request/reply bookkeeping; a worker that dies fails every pending request.
function startWorker() {
  const worker = new Worker(workerUrl);
  const pending = new Map();
  let nextId = 0;
  let dead = null;
  const failAll = (message) => {
    dead = message;
    for (const {reject} of pending.values()) reject(new Error(message));
    pending.clear();
  };
  worker.onmessage = (event) => {
    const entry = pending.get(event.data.id);
    if (entry === undefined) return;
    pending.delete(event.data.id);
    if (event.data.ok) entry.resolve(event.data);
    else entry.reject(new Error(event.data.error));
  };
  worker.onerror = (event) => {
    event.preventDefault();
    // A worker script that cannot be loaded fires an error without a message.
    failAll('the decoder worker failed: ' +
            (event.message || 'it could not be started from ' + workerUrl.href));
  };
  worker.onmessageerror = () => failAll('the decoder worker sent a message that cannot be read');
  return {
    request(message, transfer = []) {
      if (dead !== null) return Promise.reject(new Error(dead));
      const id = nextId++;
      return new Promise((resolve, reject) => {
        pending.set(id, {resolve, reject});
        worker.postMessage({...message, id}, transfer);
      });
    },
    terminate() {
      worker.terminate();
      failAll('the animation was closed');
    },
  };
}

async function open(buffer) {
  let bytes;
  if (buffer instanceof ArrayBuffer) {
    bytes = buffer.slice(0);
  } else if (ArrayBuffer.isView(buffer)) {
    bytes = buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength);
  } else {
    throw new TypeError('DDCodec.open takes an ArrayBuffer or a typed array');
  }
  const worker = startWorker();
  try {
    const reply = await worker.request({op: 'open', bytes}, [bytes]);
    return new Animation(worker, reply.info);
  } catch (e) {
    worker.terminate();
    throw e;
  }
}

export const DDCodec = {open};
