// SPDX-License-Identifier: Apache-2.0
// The ddcodec viewer: opens a .ddm stream (file picker, drag and drop, or ?src=URL), decodes
// every frame once in the API's worker and plays the animation with three.js.
// When every frame has been decoded the title reads
//   "ddcodec: F frames x V vertices, sum S, sumsq Q"
// (S and Q: the float64 sum and sum of squares of all decoded coordinates, 10 significant
// digits), which tests/web/ compares with the native decoder; any failure sets
// "ddcodec: error: <message>" and shows the message on the page.
import * as THREE from 'three';
import {OrbitControls} from 'three/addons/controls/OrbitControls.js';
import {DDCodec} from '../ddcodec.js';

// Streams without frame times play at dddec's default rate.
const FRAMES_PER_SECOND = 30;
// Decoded frames kept for playback; frames past it are decoded again when shown.
const FRAME_CACHE_BYTES = 256 * 1024 * 1024;
// One request to the worker decodes about this much, so progress shows and the page stays lively.
const BATCH_BYTES = 8 * 1024 * 1024;
// tests/web/viewer_test.mjs knows this colour: the centre of a screenshot must not be it.
const BACKGROUND = 0x1c2230;

const elements = {
  fileInput: document.getElementById('file-input'),
  sourceName: document.getElementById('source-name'),
  error: document.getElementById('error'),
  view: document.getElementById('view'),
  play: document.getElementById('play'),
  timeline: document.getElementById('timeline'),
  frameLabel: document.getElementById('frame-label'),
  vertices: document.getElementById('stat-vertices'),
  frames: document.getElementById('stat-frames'),
  triangles: document.getElementById('stat-triangles'),
  bpfv: document.getElementById('stat-bpfv'),
  open: document.getElementById('stat-open'),
  firstFrame: document.getElementById('stat-first-frame'),
  decoded: document.getElementById('stat-decoded'),
};

// --- The 3D view -------------------------------------------------------------------------------

const renderer = new THREE.WebGLRenderer({antialias: true});
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setClearColor(BACKGROUND);
elements.view.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.5));
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
// A light that moves with the camera lights whatever side the user looks at.
const headLight = new THREE.DirectionalLight(0xffffff, 1.5);
headLight.position.set(0.3, 0.5, 1);
camera.add(headLight);
scene.add(camera);
const controls = new OrbitControls(camera, renderer.domElement);
// Both sides: open meshes (a tube seen from its end, cloth) show their inside, not the background.
const material = new THREE.MeshStandardMaterial({
  color: 0xd9b37a, roughness: 0.6, metalness: 0.05, side: THREE.DoubleSide,
});

function resize() {
  const width = Math.max(1, elements.view.clientWidth);
  const height = Math.max(1, elements.view.clientHeight);
  renderer.setSize(width, height, false);
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
}
new ResizeObserver(resize).observe(elements.view);
resize();

// The mesh of the open animation (one geometry; each shown frame overwrites its positions).
function makeMesh(anim) {
  const geometry = new THREE.BufferGeometry();
  const positions = new THREE.BufferAttribute(new Float32Array(3 * anim.numVertices), 3);
  positions.setUsage(THREE.DynamicDrawUsage);
  geometry.setAttribute('position', positions);
  geometry.setIndex(new THREE.BufferAttribute(anim.indices, 1));
  const mesh = new THREE.Mesh(geometry, material);
  // The bounding sphere is the first frame's (for the camera); later frames may leave it.
  mesh.frustumCulled = false;
  return mesh;
}

function setMeshPositions(mesh, xyz) {
  const positions = mesh.geometry.getAttribute('position');
  positions.array.set(xyz);
  positions.needsUpdate = true;
  mesh.geometry.computeVertexNormals();
}

// Looks at the first frame's bounding sphere from a fixed oblique direction, all of it in view.
function fitCamera(mesh) {
  mesh.geometry.computeBoundingSphere();
  const {center, radius} = mesh.geometry.boundingSphere;
  const r = radius > 0 ? radius : 1;
  const halfFov = THREE.MathUtils.degToRad(camera.fov / 2);
  const distance = 1.1 * r / Math.sin(Math.min(halfFov, halfFov * camera.aspect));
  const direction = new THREE.Vector3(0.45, 0.35, 1).normalize();
  camera.position.copy(center).addScaledVector(direction, distance);
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();
  controls.target.copy(center);
  controls.update();
}

// --- The open animation ------------------------------------------------------------------------

// What is open now; replaced (and its animation closed) by the next open. Work for an older
// session checks `session !== current` after each await and stops.
let current = null;

class Session {
  constructor(name) {
    this.name = name;
    this.anim = null;
    this.mesh = null;
    this.cache = [];          // decoded frames kept for playback (undefined: not kept)
    this.cacheBytes = 0;
    this.shownFrame = -1;     // the frame the mesh holds
    this.wantedFrame = 0;     // the frame playback or the slider asks for
    this.fetching = false;    // an on-demand decode is in flight
    this.playing = true;
    this.playStart = 0;       // performance.now() at which frame 0 would have been shown
  }

  // xyz may be a view of a batch: a batch kept in part stays whole in memory, so the cache can
  // go over its budget by up to one batch.
  keep(frame, xyz) {
    if (this.cacheBytes + xyz.byteLength > FRAME_CACHE_BYTES) return;
    this.cache[frame] = xyz;
    this.cacheBytes += xyz.byteLength;
  }

  close() {
    if (this.anim !== null) this.anim.close();
    if (this.mesh !== null) {
      scene.remove(this.mesh);
      this.mesh.geometry.dispose();
    }
  }
}

function showError(message) {
  elements.error.textContent = message;
  elements.error.hidden = false;
  document.title = 'ddcodec: error: ' + message;
}

function resetPage(name) {
  elements.error.hidden = true;
  elements.error.textContent = '';
  elements.sourceName.textContent = name;
  for (const key of ['vertices', 'frames', 'triangles', 'bpfv', 'open', 'firstFrame', 'decoded']) {
    elements[key].textContent = '\u2013';
  }
  elements.play.disabled = true;
  elements.timeline.disabled = true;
  elements.timeline.max = 0;
  elements.timeline.value = 0;
  elements.frameLabel.textContent = 'frame \u2013';
}

// Opens a stream; read() gives its bytes (an ArrayBuffer). Replaces what was open.
async function openStream(name, read) {
  if (current !== null) current.close();
  const session = new Session(name);
  current = session;
  resetPage(name);
  document.title = 'ddcodec: loading ' + name;
  try {
    const bytes = await read();
    if (session !== current) return;
    const anim = await DDCodec.open(bytes);
    if (session !== current) {
      anim.close();
      return;
    }
    session.anim = anim;
    showStats(anim);
    document.title = 'ddcodec: decoding ' + name;
    await decodeAll(session);
  } catch (e) {
    // An older session's requests fail when it is closed: that is no error of the new one.
    if (session === current) showError(e instanceof Error ? e.message : String(e));
  }
}

function showStats(anim) {
  elements.vertices.textContent = anim.numVertices;
  elements.frames.textContent = anim.numFrames;
  elements.triangles.textContent = anim.numTriangles;
  elements.bpfv.textContent = anim.bitsPerFrameVertex.toFixed(3);
  elements.open.textContent = anim.openMs.toFixed(1) + ' ms';
  elements.timeline.max = anim.numFrames - 1;
}

// Decodes every frame once, in batches: sums for the title, frames for the cache. Frame 0 is
// asked for alone first, so the first-frame latency is one frame's and playback starts at once.
async function decodeAll(session) {
  const anim = session.anim;
  const frameFloats = 3 * anim.numVertices;
  const batchFrames = Math.max(1, Math.floor(BATCH_BYTES / (4 * frameFloats)));
  let sum = 0;
  let sumOfSquares = 0;
  const started = performance.now();
  for (let first = 0; first < anim.numFrames;) {
    const count = first === 0 ? 1 : Math.min(batchFrames, anim.numFrames - first);
    const positions = await anim.frames(first, count);
    if (session !== current) return;
    for (let i = 0; i < positions.length; ++i) {
      const x = positions[i];
      sum += x;
      sumOfSquares += x * x;
    }
    for (let f = 0; f < count; ++f) {
      session.keep(first + f, positions.subarray(f * frameFloats, (f + 1) * frameFloats));
    }
    if (first === 0) startPlayback(session, positions, performance.now() - started);
    first += count;
    elements.decoded.textContent = first + ' / ' + anim.numFrames;
  }
  document.title = 'ddcodec: ' + anim.numFrames + ' frames x ' + anim.numVertices +
      ' vertices, sum ' + sum.toPrecision(10) + ', sumsq ' + sumOfSquares.toPrecision(10);
}

// Playback time: the stream's frame times (from its first), else FRAMES_PER_SECOND. The last
// frame is shown for one mean frame interval before the loop starts again.
function frameStartMs(session, f) {
  const times = session.anim.frameTimes;
  return times.length > 0 ? 1000 * (times[f] - times[0]) : f * 1000 / FRAMES_PER_SECOND;
}

function loopMs(session) {
  const n = session.anim.numFrames;
  const times = session.anim.frameTimes;
  if (times.length < 2) return n * 1000 / FRAMES_PER_SECOND;
  const span = 1000 * (times[n - 1] - times[0]);
  return span + span / (n - 1);
}

// The last frame whose start is at or before ms into the loop (binary search).
function frameAtMs(session, ms) {
  const t = ms % loopMs(session);
  let lo = 0, hi = session.anim.numFrames - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (frameStartMs(session, mid) <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}

function startPlayback(session, firstFrame, latencyMs) {
  elements.firstFrame.textContent = latencyMs.toFixed(1) + ' ms';
  session.mesh = makeMesh(session.anim);
  setMeshPositions(session.mesh, firstFrame);
  session.shownFrame = 0;
  scene.add(session.mesh);
  fitCamera(session.mesh);
  session.playStart = performance.now();
  elements.play.disabled = false;
  elements.play.textContent = 'Pause';
  elements.timeline.disabled = false;
  showFrameLabel(session);
}

function showFrameLabel(session) {
  const anim = session.anim;
  const name = anim.frameNames && anim.frameNames[session.wantedFrame];
  elements.frameLabel.textContent = 'frame ' + session.wantedFrame + ' / ' + anim.numFrames +
      (name ? ' (' + name + ')' : '');
}

// Puts the wanted frame on the mesh: from the cache, else decoded on demand (one at a time;
// the frame wanted when it arrives is asked for next).
function showWantedFrame(session) {
  const frame = session.wantedFrame;
  if (frame === session.shownFrame || session.fetching) return;
  const cached = session.cache[frame];
  if (cached !== undefined) {
    setMeshPositions(session.mesh, cached);
    session.shownFrame = frame;
    return;
  }
  session.fetching = true;
  session.anim.frame(frame).then((xyz) => {
    session.fetching = false;
    if (session !== current) return;
    setMeshPositions(session.mesh, xyz);
    session.shownFrame = frame;
  }, (e) => {
    session.fetching = false;
    if (session === current) showError(e instanceof Error ? e.message : String(e));
  });
}

function tick(now) {
  const session = current;
  if (session !== null && session.mesh !== null) {
    if (session.playing) {
      // rAF's time is the frame's start, which can precede playStart, taken later.
      const elapsedMs = Math.max(0, now - session.playStart);
      const frame = frameAtMs(session, elapsedMs);
      if (frame !== session.wantedFrame) {
        session.wantedFrame = frame;
        elements.timeline.value = frame;
        showFrameLabel(session);
      }
    }
    showWantedFrame(session);
  }
  controls.update();
  renderer.render(scene, camera);
  requestAnimationFrame(tick);
}
requestAnimationFrame(tick);

// --- Controls and sources ----------------------------------------------------------------------

elements.play.addEventListener('click', () => {
  const session = current;
  if (session === null || session.mesh === null) return;
  session.playing = !session.playing;
  // Resume from the frame on screen.
  if (session.playing) {
    session.playStart = performance.now() - frameStartMs(session, session.wantedFrame);
  }
  elements.play.textContent = session.playing ? 'Pause' : 'Play';
});

elements.timeline.addEventListener('input', () => {
  const session = current;
  if (session === null || session.mesh === null) return;
  session.playing = false;
  elements.play.textContent = 'Play';
  session.wantedFrame = Number(elements.timeline.value);
  showFrameLabel(session);
});

function openFile(file) {
  openStream(file.name, () => file.arrayBuffer());
}

elements.fileInput.addEventListener('change', () => {
  const file = elements.fileInput.files[0];
  // Cleared, so that choosing the same file again opens it again.
  elements.fileInput.value = '';
  if (file !== undefined) openFile(file);
});

// Drag and drop anywhere on the page; the browser must not navigate to the dropped file.
document.addEventListener('dragover', (event) => {
  event.preventDefault();
  document.body.classList.add('dragging');
});
document.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
document.addEventListener('drop', (event) => {
  event.preventDefault();
  document.body.classList.remove('dragging');
  const file = event.dataTransfer.files[0];
  if (file !== undefined) openFile(file);
});

async function fetchStream(url) {
  let response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw new Error('cannot fetch ' + url + ': ' + (e instanceof Error ? e.message : e));
  }
  if (!response.ok) {
    throw new Error('cannot fetch ' + url + ': HTTP ' + response.status +
                    (response.statusText ? ' ' + response.statusText : ''));
  }
  return response.arrayBuffer();
}

// ?src=URL, relative to this page.
const src = new URLSearchParams(location.search).get('src');
if (src !== null) {
  let url;
  try {
    url = new URL(src, location.href).href;
  } catch (e) {
    showError('?src=' + src + ' is not a URL');
  }
  if (url !== undefined) openStream(url, () => fetchStream(url));
}
