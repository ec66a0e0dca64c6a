// hsm viewer: one scene (scene.json + scene.glb) in three.js, served by `hsm view`.
// Coordinates are the project's: metres, +Y up, floor XZ (glTF's frame, so no conversion).
// Scriptable through window.hsmViewer (see the bottom of this file).

import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const LEVELS = ['floor', 'wall', 'ceiling', 'small'];
const EYE_HEIGHT = 1.6;
const WALK_SPEED = 1.6; // m/s
const HIGHLIGHT = new THREE.Color(0x2f6bff);

const canvas = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.outputColorSpace = THREE.SRGBColorSpace;
renderer.shadowMap.enabled = true;
renderer.shadowMap.type = THREE.PCFShadowMap;

const world = new THREE.Scene();
world.background = new THREE.Color(0xf4f4f1);
const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 200);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;
controls.screenSpacePanning = true;

const hemi = new THREE.HemisphereLight(0xffffff, 0xc8c2b6, 2.4);
world.add(hemi);
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.castShadow = true;
sun.shadow.mapSize.set(1024, 1024);
sun.shadow.bias = -0.0005;
sun.shadow.normalBias = 0.02;
world.add(sun, sun.target);

let dirty = true; // a frame is due (see frame())
const state = {
  list: null, name: null, data: null, root: null,
  objects: new Map(),      // id -> {data, node, materials, wall: wall index it hangs on or null}
  shell: [],               // {node, wall: index or null}
  walls: [],               // {a: [x, z], inward: [x, z]}
  levels: Object.fromEntries(LEVELS.map((l) => [l, true])),
  shellOn: true, cutaway: true, selected: null, box: null, bounds: null,
  walk: null, ready: false, error: null, frames: 0,
  rooms: new Map(),        // a building's room id -> shown (empty for a one-room scene)
};

// ---------------------------------------------------------------------------------------------
// loading

function srgbToLinear(c) { return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4); }

function linearizeColors(geometry) {
  // trimesh writes sRGB face colours into COLOR_0, which glTF defines as linear
  const attr = geometry.getAttribute('color');
  if (!attr || geometry.userData.hsmLinear) return;
  const out = new Float32Array(attr.count * attr.itemSize);
  for (let i = 0; i < attr.count; i++) {
    for (let k = 0; k < attr.itemSize; k++) {
      const v = [attr.getX(i), attr.getY(i), attr.getZ(i), attr.itemSize > 3 ? attr.getW(i) : 1][k];
      out[i * attr.itemSize + k] = k < 3 ? srgbToLinear(v) : v;
    }
  }
  geometry.setAttribute('color', new THREE.BufferAttribute(out, attr.itemSize));
  geometry.userData.hsmLinear = true;
}

function roomWalls(room) {
  const v = room.vertices;
  let area = 0;
  for (let i = 0; i < v.length; i++) {
    const [x0, z0] = v[i], [x1, z1] = v[(i + 1) % v.length];
    area += x0 * z1 - x1 * z0;
  }
  const sign = area > 0 ? 1 : -1;
  return v.map((a, i) => {
    const b = v[(i + 1) % v.length];
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]) || 1;
    const d = [(b[0] - a[0]) / len, (b[1] - a[1]) / len];
    return { a, inward: [-sign * d[1], sign * d[0]] };
  });
}

function clearScene() {
  if (state.root) {
    world.remove(state.root);
    state.root.traverse((o) => {
      if (o.isMesh) {
        o.geometry.dispose();
        (Array.isArray(o.material) ? o.material : [o.material]).forEach((m) => m.dispose());
      }
    });
  }
  if (state.box) { world.remove(state.box); state.box = null; }
  state.root = null;
  state.objects = new Map();
  state.shell = [];
  state.selected = null;
  state.rooms = new Map();
}

function roomShown(id) {
  return id === null || id === undefined || state.rooms.get(id) !== false;
}

function buildRoomToggles(data) {
  // a building: one checkbox per room, to switch its shell and objects on and off
  const box = document.getElementById('room-toggles');
  box.replaceChildren();
  box.hidden = !data.rooms;
  for (const r of data.rooms || []) {
    state.rooms.set(r.id, true);
    const label = document.createElement('label');
    label.title = `${r.room_type}: ${r.text || ''}`;
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.checked = true;
    input.dataset.room = r.id;
    input.addEventListener('change', () => setRoom(r.id, input.checked));
    label.append(input, ` ${r.id}`);
    box.append(label);
  }
}

function setRoom(id, on) {
  if (!state.rooms.has(id)) throw new Error(`unknown room ${id}`);
  state.rooms.set(id, !!on);
  const input = document.querySelector(`input[data-room="${CSS.escape(id)}"]`);
  if (input) input.checked = !!on;
  applyVisibility();
}

async function loadScene(name) {
  document.body.dataset.state = 'loading';
  state.ready = false;
  const base = `/scene/${encodeURIComponent(name)}/`;
  const [data, gltf] = await Promise.all([
    fetch(base + 'scene.json').then((r) => { if (!r.ok) throw new Error(`scene.json: HTTP ${r.status}`); return r.json(); }),
    new GLTFLoader().loadAsync(base + 'scene.glb'),
  ]);
  clearScene();
  state.name = name;
  state.data = data;
  state.walls = roomWalls(data.room);
  buildRoomToggles(data);
  const byId = new Map(data.objects.map((o) => [o.id, o]));
  const regionWall = new Map(data.regions.filter((r) => r.kind === 'wall').map((r) => [r.id, r.wall_index]));
  const root = gltf.scene;
  root.traverse((node) => {
    if (node.isMesh) {
      linearizeColors(node.geometry);
      node.material = node.material.clone();
      node.material.vertexColors = !!node.geometry.getAttribute('color');
      node.material.metalness = 0; // glTF's default material is fully metallic; ours are plain paint
      node.material.roughness = 0.85;
      node.castShadow = true;
      node.receiveShadow = true;
    }
  });
  root.traverse((node) => {
    const orig = node.userData && node.userData.name;
    if (!orig) return;
    if (byId.has(orig) && !state.objects.has(orig)) {
      const materials = [];
      node.traverse((m) => { if (m.isMesh) materials.push(m.material); });
      const o = byId.get(orig);
      // a building's wall indexes are its rooms' own: its walls are never cut away
      const wall = !data.rooms && o.support && regionWall.has(o.support.region_id) ? regionWall.get(o.support.region_id) : null;
      state.objects.set(orig, { data: o, node, materials, wall });
      if (o.level === 'ceiling') node.traverse((m) => { if (m.isMesh) m.castShadow = false; });
    } else if (orig.startsWith('room/')) {
      const m = orig.match(/^room\/wall_(\d+)_\d+$/);
      state.shell.push({ node, wall: m ? Number(m[1]) : null, room: null });
      if (!m) node.traverse((o) => { if (o.isMesh) o.castShadow = false; });
    } else if (data.rooms && /^[^/]+\/room\//.test(orig)) {
      // a building's room shell, <room id>/room/...: never cut away (walk through its doors)
      const room = orig.split('/')[0];
      state.shell.push({ node, wall: null, room });
      if (!orig.includes('/wall_')) node.traverse((o) => { if (o.isMesh) o.castShadow = false; });
    }
  });
  state.root = root;
  world.add(root);
  const box = new THREE.Box3().setFromObject(root);
  state.bounds = box;
  const c = box.getCenter(new THREE.Vector3()), s = box.getSize(new THREE.Vector3());
  const r = s.length() / 2;
  Object.assign(sun.shadow.camera, { left: -r, right: r, top: r, bottom: -r, near: 0.1, far: r * 5 });
  sun.shadow.camera.updateProjectionMatrix();
  document.getElementById('title').textContent =
    `${name} · ${data.room.room_type} · ${data.objects.length} objects`;
  document.getElementById('title').title = data.text;
  document.querySelectorAll('#scene-list li').forEach((li) => li.classList.toggle('current', li.dataset.name === name));
  applyVisibility();
  setView('corner');
  showInfo(null);
  showReport();
  state.ready = true;
  document.body.dataset.state = 'ready';
  return { name, objects: data.objects.length };
}

// ---------------------------------------------------------------------------------------------
// visibility, views, walking

function wallCut(i) {
  // a wall is cut away while the camera is on its outer side (orbiting outside the room)
  if (!state.cutaway || state.walk || i === null || i === undefined) return false;
  const w = state.walls[i], eye = camera.position;
  return (eye.x - w.a[0]) * w.inward[0] + (eye.z - w.a[1]) * w.inward[1] < 0;
}

function placeSun() {
  // the key light stands above and beside the camera, so the faces in view are lit
  if (!state.bounds) return;
  const c = state.bounds.getCenter(new THREE.Vector3());
  const r = state.bounds.getSize(new THREE.Vector3()).length() / 2;
  const h = new THREE.Vector2(camera.position.x - c.x, camera.position.z - c.z);
  if (h.lengthSq() < 1e-6) h.set(0.5, 1);
  h.normalize().rotateAround(new THREE.Vector2(0, 0), THREE.MathUtils.degToRad(35));
  const el = THREE.MathUtils.degToRad(state.walk ? 70 : 55);
  sun.position.set(c.x + h.x * Math.cos(el) * r * 2, c.y + Math.sin(el) * r * 2, c.z + h.y * Math.cos(el) * r * 2);
  sun.target.position.copy(c);
  sun.target.updateMatrixWorld();
}

function applyVisibility() {
  placeSun();
  for (const rec of state.objects.values()) {
    rec.node.visible = !!state.levels[rec.data.level] && !(state.shellOn && wallCut(rec.wall))
      && roomShown(rec.data.room_id);
  }
  for (const s of state.shell) s.node.visible = state.shellOn && !wallCut(s.wall) && roomShown(s.room);
  invalidate();
}

function setLevel(level, on) {
  if (!(level in state.levels)) throw new Error(`unknown level ${level}`);
  state.levels[level] = !!on;
  const box = document.querySelector(`input[data-level="${level}"]`);
  if (box) box.checked = !!on;
  applyVisibility();
}

function setShell(on) {
  state.shellOn = !!on;
  document.getElementById('shell').checked = !!on;
  applyVisibility();
}

function setView(name) {
  if (state.walk) stopWalk();
  const box = state.bounds;
  if (!box) return;
  const c = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
  const target = new THREE.Vector3(c.x, Math.min(size.y * 0.25, 0.8), c.z);
  let dir;
  if (name === 'top') dir = new THREE.Vector3(0, 1, 1e-4);
  else if (name === 'front') dir = new THREE.Vector3(0, Math.sin(Math.PI / 6), Math.cos(Math.PI / 6));
  else {
    const sx = name === 'corner2' ? -1 : 1;
    const h = new THREE.Vector2(sx * size.x, sx * size.z).normalize();
    dir = new THREE.Vector3(h.x * Math.SQRT1_2, Math.SQRT1_2, h.y * Math.SQRT1_2);
  }
  if (name === 'top') target.set(c.x, 0, c.z);
  dir.normalize();
  // the nearest distance at which every corner of the scene's box is inside 92% of the frame
  const corners = [];
  for (const x of [box.min.x, box.max.x]) for (const y of [box.min.y, box.max.y]) for (const z of [box.min.z, box.max.z]) {
    corners.push(new THREE.Vector3(x, y, z));
  }
  const fits = (d) => {
    camera.position.copy(target).addScaledVector(dir, d);
    camera.up.set(0, 1, 0);
    camera.lookAt(target);
    camera.updateMatrixWorld();
    return corners.every((p) => {
      const q = p.clone().project(camera);
      return Math.abs(q.x) <= 0.92 && Math.abs(q.y) <= 0.92 && q.z < 1;
    });
  };
  let lo = 0.5, hi = 200;
  for (let i = 0; i < 40; i++) { const mid = (lo + hi) / 2; if (fits(mid)) hi = mid; else lo = mid; }
  camera.position.copy(target).addScaledVector(dir, hi);
  camera.up.set(0, 1, 0);
  controls.target.copy(target);
  controls.update();
  camera.updateMatrixWorld();
  applyVisibility();
  document.querySelectorAll('button[data-view]').forEach((b) => b.classList.toggle('active', b.dataset.view === name));
}

function startWalk() {
  if (!state.bounds) return;
  if (state.walk) return;
  const c = state.bounds.getCenter(new THREE.Vector3());
  state.walk = { yaw: Math.PI, pitch: -0.1, keys: new Set(), last: performance.now() };
  controls.enabled = false;
  camera.position.set(c.x, EYE_HEIGHT, c.z);
  walkLook();
  applyVisibility();
  document.getElementById('walk').classList.add('active');
  document.querySelectorAll('button[data-view]').forEach((b) => b.classList.remove('active'));
  canvas.focus();
}

function stopWalk() {
  state.walk = null;
  controls.enabled = true;
  document.getElementById('walk').classList.remove('active');
}

function walkLook() {
  const w = state.walk;
  const d = new THREE.Vector3(Math.sin(w.yaw) * Math.cos(w.pitch), Math.sin(w.pitch), Math.cos(w.yaw) * Math.cos(w.pitch));
  camera.lookAt(camera.position.clone().add(d));
  invalidate();
}

function walkStep(now) {
  const w = state.walk;
  const dt = Math.min((now - w.last) / 1000, 0.25);
  w.last = now;
  let f = 0, s = 0;
  if (w.keys.has('w') || w.keys.has('arrowup')) f += 1;
  if (w.keys.has('s') || w.keys.has('arrowdown')) f -= 1;
  if (w.keys.has('a') || w.keys.has('arrowleft')) s -= 1;
  if (w.keys.has('d') || w.keys.has('arrowright')) s += 1;
  if (!f && !s) return;
  const speed = WALK_SPEED * (w.keys.has('shift') ? 2.5 : 1) * dt;
  const fwd = new THREE.Vector2(Math.sin(w.yaw), Math.cos(w.yaw));
  const right = new THREE.Vector2(-fwd.y, fwd.x);
  const p = camera.position, b = state.bounds;
  p.x = THREE.MathUtils.clamp(p.x + (fwd.x * f - right.x * s) * speed, b.min.x + 0.15, b.max.x - 0.15);
  p.z = THREE.MathUtils.clamp(p.z + (fwd.y * f - right.y * s) * speed, b.min.z + 0.15, b.max.z - 0.15);
  walkLook();
}

// ---------------------------------------------------------------------------------------------
// picking and the panels

const raycaster = new THREE.Raycaster();

function shown(o) {
  for (let n = o; n; n = n.parent) if (!n.visible) return false;
  return true;
}

function ownerOf(o) {
  for (let n = o; n; n = n.parent) {
    const name = n.userData && n.userData.name;
    if (name && state.objects.has(name) && state.objects.get(name).node === n) return name;
    if (name && name.startsWith('room/')) return null;
  }
  return null;
}

function pickId(x, y) {
  const rect = canvas.getBoundingClientRect();
  const ndc = new THREE.Vector2((x / rect.width) * 2 - 1, -(y / rect.height) * 2 + 1);
  camera.updateMatrixWorld();
  raycaster.setFromCamera(ndc, camera);
  if (!state.root) return null;
  for (const hit of raycaster.intersectObject(state.root, true)) {
    if (!shown(hit.object)) continue;
    return ownerOf(hit.object); // the first visible surface decides (walls and the floor pick nothing)
  }
  return null;
}

function describe(id) {
  const rec = state.objects.get(id);
  if (!rec) return null;
  const o = rec.data;
  const motif = findMotif(o.motif_id);
  return {
    id: o.id, category: o.category, description: o.description, level: o.level,
    support: o.support ? { region: o.support.region_id, parent: o.support.parent_id } : null,
    supports: state.data.objects.filter((c) => c.support && c.support.parent_id === o.id).map((c) => c.id),
    motif: motif ? { id: motif.node.id, type: motif.node.type, description: motif.node.description,
      args: motif.node.args, with: allIds(motif.node).filter((x) => x !== o.id),
      parents: motif.path.map((n) => `${n.type} (${n.id})`) } : null,
    position: o.transform.position, yaw_deg: o.transform.yaw_deg, dimensions: o.dimensions,
    asset: o.asset.source + ':' + o.asset.id, substituted_from: o.asset.substituted_from,
  };
}

function allIds(node) { return [...node.object_ids, ...node.children.flatMap(allIds)]; }

function findMotif(id, nodes = state.data ? state.data.motifs : [], path = []) {
  if (!id) return null;
  for (const n of nodes) {
    if (n.id === id) return { node: n, path };
    const found = findMotif(id, n.children, [...path, n]);
    if (found) return found;
  }
  return null;
}

function select(id) {
  for (const rec of state.objects.values()) {
    rec.materials.forEach((m) => { if (m.emissive) m.emissive.setRGB(0, 0, 0); });
  }
  if (state.box) { world.remove(state.box); state.box.dispose(); state.box = null; }
  state.selected = id && state.objects.has(id) ? id : null;
  if (state.selected) {
    const rec = state.objects.get(state.selected);
    rec.materials.forEach((m) => { if (m.emissive) m.emissive.copy(HIGHLIGHT).multiplyScalar(0.45); });
    state.box = new THREE.BoxHelper(rec.node, 0xffb000);
    world.add(state.box);
  }
  showInfo(state.selected);
  invalidate();
  return state.selected ? describe(state.selected) : null;
}

function pick(x, y) { return select(pickId(x, y)); }

function esc(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
}
function link(id) { return id ? `<a class="obj" data-id="${esc(id)}">${esc(id)}</a>` : '<span class="muted">room</span>'; }
function fmt(v) { return v.map((x) => Number(x).toFixed(2)).join(', '); }

function showInfo(id) {
  const el = document.getElementById('info');
  const d = id ? describe(id) : null;
  if (!d) { el.innerHTML = '<h2>Object</h2><p class="muted">Click an object.</p>'; return; }
  const rows = [
    ['id', esc(d.id)], ['category', esc(d.category)], ['description', esc(d.description || '—')],
    ['level', esc(d.level)],
    ['stands on', d.support ? `${link(d.support.parent)} <span class="muted">(${esc(d.support.region)})</span>` : '—'],
    ['supports', d.supports.length ? d.supports.map(link).join(', ') : '—'],
  ];
  if (d.motif) {
    rows.push(['motif', `${esc(d.motif.type)} <span class="muted">${esc(d.motif.id)}</span>`]);
    rows.push(['', esc(d.motif.description)]);
    if (d.motif.with.length) rows.push(['with', d.motif.with.map(link).join(', ')]);
    if (d.motif.parents.length) rows.push(['inside', esc(d.motif.parents.join(' › '))]);
  }
  rows.push(['position', `${fmt(d.position)} m, yaw ${Number(d.yaw_deg).toFixed(0)}°`]);
  rows.push(['size', `${fmt(d.dimensions)} m`]);
  rows.push(['asset', esc(d.asset) + (d.substituted_from ? ` <span class="muted">(asked: ${esc(d.substituted_from)})</span>` : '')]);
  el.innerHTML = '<h2>Object</h2><dl>' + rows.map(([k, v]) => `<dt>${k}</dt><dd>${v}</dd>`).join('') + '</dl>';
}

function showReport() {
  const rep = state.data.report || {};
  const unplaced = rep.unplaced || [];
  const approx = [
    ...(rep.substitutions || []).map((s) => `${esc(s.requested)} → ${esc(s.used)}: ${esc(s.reason)}`),
    ...state.data.objects.filter((o) => o.asset.source === 'box').map((o) => `${link(o.id)} drawn as a plain box`),
  ];
  const warnings = rep.warnings || [], moved = rep.moved || [];
  const count = (n, bad) => `<span class="count${n && bad ? ' bad' : ''}">${n}</span>`;
  const list = (items) => (items.length ? `<ul>${items.map((x) => `<li>${x}</li>`).join('')}</ul>` : '<p class="muted">none</p>');
  document.getElementById('report').innerHTML = '<h2>Report</h2>' +
    `<div>not placed ${count(unplaced.reduce((a, u) => a + u.requested - u.placed, 0), true)}</div>` +
    list(unplaced.map((u) => `${esc(u.name)} ×${u.requested - u.placed} <span class="muted">[${esc(u.stage)}]</span> ${esc(u.reason)}`)) +
    `<div>approximated ${count(approx.length, true)}</div>` + list(approx) +
    `<div>warnings ${count(warnings.length, true)}</div>` + list(warnings.map(esc)) +
    `<details><summary>moved by the optimiser ${count(moved.length, false)}</summary>${list(moved.map(esc))}</details>`;
}

// ---------------------------------------------------------------------------------------------
// events, resizing, the frame loop

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (!w || !h) return;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  invalidate();
}
new ResizeObserver(resize).observe(canvas);

let down = null;
canvas.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY, moved: false }; });
canvas.addEventListener('pointermove', (e) => {
  if (!down) return;
  if (Math.abs(e.clientX - down.x) + Math.abs(e.clientY - down.y) > 4) down.moved = true;
  if (state.walk && down.moved) {
    state.walk.yaw -= e.movementX * 0.005;
    state.walk.pitch = THREE.MathUtils.clamp(state.walk.pitch - e.movementY * 0.005, -1.3, 1.3);
    walkLook();
  }
});
canvas.addEventListener('pointerup', (e) => {
  if (down && !down.moved && e.button === 0) {
    const rect = canvas.getBoundingClientRect();
    pick(e.clientX - rect.left, e.clientY - rect.top);
  }
  down = null;
});
canvas.tabIndex = 0;
window.addEventListener('keydown', (e) => {
  if (e.key === 'Escape' && state.walk) { setView('corner'); return; }
  if (state.walk) { state.walk.keys.add(e.key.toLowerCase()); e.preventDefault(); }
});
window.addEventListener('keyup', (e) => { if (state.walk) state.walk.keys.delete(e.key.toLowerCase()); });
controls.addEventListener('change', applyVisibility);

document.querySelectorAll('input[data-level]').forEach((box) => box.addEventListener('change', () => setLevel(box.dataset.level, box.checked)));
document.getElementById('shell').addEventListener('change', (e) => setShell(e.target.checked));
document.getElementById('cutaway').addEventListener('change', (e) => { state.cutaway = e.target.checked; applyVisibility(); });
document.querySelectorAll('button[data-view]').forEach((b) => b.addEventListener('click', () => setView(b.dataset.view)));
document.getElementById('walk').addEventListener('click', () => (state.walk ? setView('corner') : startWalk()));
document.getElementById('side').addEventListener('click', (e) => {
  const a = e.target.closest('a.obj');
  if (a) select(a.dataset.id);
});

// Frames are drawn on demand (after a change), so an idle viewer costs nothing.
function invalidate() { dirty = true; }

function frame(now) {
  if (state.walk) walkStep(now); // moves (and invalidates) only while a key is held
  if (dirty) {
    dirty = false;
    if (state.box) state.box.update();
    renderer.render(world, camera);
    state.frames += 1;
  }
  requestAnimationFrame(frame);
}

async function start() {
  try {
    resize();
    const list = await fetch('/api/scenes').then((r) => r.json());
    state.list = list;
    if (list.mode === 'batch') {
      document.getElementById('scenes').hidden = false;
      document.getElementById('scene-list').innerHTML = list.scenes.map((s) => `
        <li data-name="${esc(s.name)}" title="${esc(s.text)}">
          ${s.thumbnail ? `<img src="${esc(s.thumbnail)}" alt="" loading="lazy">` : ''}
          <div class="name">${esc(s.name)}</div>
          <div class="meta">${esc(s.room_type || '?')} · ${s.objects ?? '?'} objects · ${esc(s.text)}</div>
        </li>`).join('');
      document.querySelectorAll('#scene-list li').forEach((li) => li.addEventListener('click', () => {
        history.replaceState(null, '', '#scene=' + encodeURIComponent(li.dataset.name));
        loadScene(li.dataset.name);
      }));
      requestAnimationFrame(resize);
    }
    const wanted = decodeURIComponent((location.hash.match(/scene=([^&]+)/) || [])[1] || '');
    const names = list.scenes.map((s) => s.name);
    await loadScene(names.includes(wanted) ? wanted : names[0]);
  } catch (err) {
    state.error = String(err);
    document.body.dataset.state = 'error';
    document.getElementById('title').textContent = 'error: ' + err;
    console.error(err);
  }
}

requestAnimationFrame(frame);
start();

// ---------------------------------------------------------------------------------------------
// the scripting API

window.hsmViewer = {
  /** true once a scene is loaded and shown */
  get ready() { return state.ready; },
  get error() { return state.error; },
  get scene() { return state.name; },
  /** scenes served: [{name, objects, room_type, text, thumbnail}] */
  scenes() { return state.list ? state.list.scenes : []; },
  loadScene,
  /** pick at canvas pixel (x, y), CSS pixels from its top-left; selects and returns the object or null */
  pick,
  /** select (highlight, show) an object by id; null clears */
  select,
  /** every object: id, category, level, visible, bbox centre on the canvas (CSS px) */
  objects() {
    const rect = canvas.getBoundingClientRect();
    camera.updateMatrixWorld();
    return [...state.objects.values()].map(({ data, node }) => {
      const box = new THREE.Box3().setFromObject(node);
      const c = box.getCenter(new THREE.Vector3());
      const p = c.clone().project(camera);
      return {
        id: data.id, category: data.category, level: data.level, description: data.description,
        visible: shown(node),
        center: [c.x, c.y, c.z], min: box.min.toArray(), max: box.max.toArray(),
        screen: [(p.x + 1) / 2 * rect.width, (1 - p.y) / 2 * rect.height],
        onScreen: Math.abs(p.x) <= 1 && Math.abs(p.y) <= 1 && p.z < 1,
      };
    });
  },
  describe,
  setLevel, setShell, setRoom,
  /** a building's rooms and whether each is shown ({} for a one-room scene) */
  get rooms() { return Object.fromEntries(state.rooms); },
  setCutaway(on) { state.cutaway = !!on; document.getElementById('cutaway').checked = !!on; applyVisibility(); },
  setView, startWalk, stopWalk,
  /** camera position and viewing direction, world frame (metres, +Y up) */
  camera() {
    const d = camera.getWorldDirection(new THREE.Vector3());
    return { position: camera.position.toArray(), direction: d.toArray(), walking: !!state.walk };
  },
  get levels() { return { ...state.levels }; },
  get selected() { return state.selected; },
  /** frames drawn so far (frames are drawn on demand) */
  get frames() { return state.frames; },
};
