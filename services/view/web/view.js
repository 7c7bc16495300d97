// helix-view's page: the events of /events (services/view/view_model.hpp) drawn live. NED is
// shown with three.js's y up: x east, y up (-down), z south (-north). window.helixView holds
// what is drawn, for a test (and a curious user) to read.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const MAX_POINTS = 20000;  // the server's kMaxPoints
const view = {
  events: 0, planSamples: 0, drawnPlanSamples: 0, flownPoints: 0, seriesPoints: 0,
  webgl: false, frames: 0, primitive: '', mode: '', modesSeen: [], services: 0,
};
window.helixView = view;

const $ = (id) => document.getElementById(id);
const deg = (r) => (r * 180 / Math.PI).toFixed(1);
const toThree = (r) => new THREE.Vector3(r[1], -r[2], -r[0]);

// ---- 3-D scene ------------------------------------------------------------------------------
const container = $('scene');
let renderer = null;
let dirty = true;  // a frame is drawn only when something changed: the page stays light
try {
  renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  view.webgl = true;
} catch (e) {
  container.insertAdjacentHTML('beforeend', `<p class="bad">no WebGL: ${e.message}</p>`);
}
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x10141a);
const camera = new THREE.PerspectiveCamera(45, 1, 1, 50000);
camera.position.set(-600, 500, 900);
let controls = null;
if (renderer) {
  container.appendChild(renderer.domElement);
  controls = new OrbitControls(camera, renderer.domElement);
  controls.addEventListener('change', () => (dirty = true));
}
scene.add(new THREE.AmbientLight(0xffffff, 0.7));
const sun = new THREE.DirectionalLight(0xffffff, 0.8);
sun.position.set(1, 2, 1);
scene.add(sun);
let grid = null;

const planLine = new THREE.Line(new THREE.BufferGeometry(),
  new THREE.LineBasicMaterial({ color: 0x5e81ac }));
const waypointPath = new THREE.Line(new THREE.BufferGeometry(),
  new THREE.LineDashedMaterial({ color: 0x7b8594, dashSize: 20, gapSize: 12 }));
const waypoints = new THREE.Group();
const flownPositions = new Float32Array(MAX_POINTS * 3);
const flownGeometry = new THREE.BufferGeometry();
flownGeometry.setAttribute('position', new THREE.BufferAttribute(flownPositions, 3));
flownGeometry.setDrawRange(0, 0);
const flownLine = new THREE.Line(flownGeometry, new THREE.LineBasicMaterial({ color: 0xd08770 }));
flownLine.frustumCulled = false;
scene.add(planLine, waypointPath, waypoints, flownLine);

// The vehicle in its body axes mapped to the display: nose along -z, right along +x, up +y.
const vehicle = new THREE.Group();
const body = new THREE.Mesh(new THREE.BoxGeometry(0.25, 0.3, 1.0),
  new THREE.MeshLambertMaterial({ color: 0xeceff4 }));
const rotor = new THREE.Mesh(new THREE.CylinderGeometry(0.65, 0.65, 0.02, 32),
  new THREE.MeshLambertMaterial({ color: 0x88c0d0, transparent: true, opacity: 0.6 }));
rotor.position.y = 0.22;
const tail = new THREE.Mesh(new THREE.BoxGeometry(0.06, 0.06, 0.8),
  new THREE.MeshLambertMaterial({ color: 0xeceff4 }));
tail.position.z = 0.8;
vehicle.add(body, rotor, tail, new THREE.AxesHelper(0.9));
vehicle.visible = false;
scene.add(vehicle);
const NED_TO_THREE = new THREE.Matrix4().set(0, 1, 0, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0, 0, 0, 1);

function resize() {
  if (!renderer) return;
  const w = container.clientWidth, h = container.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  dirty = true;
}
window.addEventListener('resize', resize);

let plan = null;
let vehicleScale = 20;
function showPlan(p) {
  plan = p;
  const pts = p.samples.r_ned.map(toThree);
  planLine.geometry.dispose();
  planLine.geometry = new THREE.BufferGeometry().setFromPoints(pts);
  view.planSamples = p.samples.t.length;
  view.drawnPlanSamples = planLine.geometry.getAttribute('position').count;
  const wps = p.waypoints_ned.map(toThree);
  waypointPath.geometry.dispose();
  waypointPath.geometry = new THREE.BufferGeometry().setFromPoints(wps);
  waypointPath.computeLineDistances();
  waypoints.clear();
  const box = new THREE.Box3().setFromPoints(pts.concat(wps));
  const size = box.getSize(new THREE.Vector3());
  const extent = Math.max(size.x, size.y, size.z, 50);
  vehicleScale = extent / 25;
  for (const w of wps) {
    const s = new THREE.Mesh(new THREE.SphereGeometry(extent / 150, 16, 12),
      new THREE.MeshLambertMaterial({ color: 0xebcb8b }));
    s.position.copy(w);
    waypoints.add(s);
  }
  if (grid) scene.remove(grid);
  const span = Math.ceil(extent * 1.4 / 100) * 100;
  grid = new THREE.GridHelper(span, span / 50, 0x3b4252, 0x262c36);
  const center = box.getCenter(new THREE.Vector3());
  grid.position.set(center.x, 0, center.z);
  scene.add(grid);
  if (controls) {  // the whole plan in view, from the south-west and above
    const radius = box.getBoundingSphere(new THREE.Sphere()).radius;
    const distance = 1.05 * radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
    controls.target.copy(center);
    camera.position.copy(center).add(new THREE.Vector3(-0.35, 0.75, 0.55).normalize().multiplyScalar(distance));
    controls.update();
  }
  $('plan-title').textContent = `${p.vehicle_id}: ${p.planning_mode} plan ${p.request_id}, ` +
    `${p.total_duration.toFixed(1)} s, ${p.primitives.length} primitives, ` +
    `${p.samples.t.length} samples, max n ${p.max_load_factor.toFixed(2)} (library ${p.library_id})`;
  drawPlots();
}

function showState(s) {
  if (s.flown_reset) view.flownPoints = 0;
  for (const r of s.flown) {
    if (view.flownPoints >= MAX_POINTS) break;
    const v = toThree(r);
    flownPositions.set([v.x, v.y, v.z], 3 * view.flownPoints++);
  }
  flownGeometry.setDrawRange(0, view.flownPoints);
  flownGeometry.attributes.position.needsUpdate = true;
  vehicle.visible = true;
  vehicle.position.copy(toThree(s.r_ned));
  const R = new THREE.Matrix4().makeRotationFromQuaternion(
    new THREE.Quaternion(s.q[1], s.q[2], s.q[3], s.q[0]));
  const shown = NED_TO_THREE.clone().multiply(R).multiply(NED_TO_THREE.clone().transpose());
  vehicle.quaternion.setFromRotationMatrix(shown);
  vehicle.scale.setScalar(vehicleScale);
  if ($('follow').checked && controls) {
    const offset = camera.position.clone().sub(controls.target);
    controls.target.copy(vehicle.position);
    camera.position.copy(vehicle.position).add(offset);
  }
  $('vehicle').textContent = `${s.vehicle_id}, t ${s.t.toFixed(2)} s`;
  $('speed').textContent = `${s.speed.toFixed(2)} m/s`;
  $('attitude').textContent = `${deg(s.attitude[0])}° ${deg(s.attitude[1])}° ${deg(s.attitude[2])}°`;
}

// ---- tracking: status and plots -------------------------------------------------------------
const series = { t: [], load_factor: [], load_factor_goal: [], position_error: [], b1: [], b2: [], b3: [] };
function showTracking(k) {
  if (k.series_reset) for (const key in series) series[key].length = 0;
  const s = k.series;
  for (let i = 0; i < s.t.length; ++i) {
    series.t.push(s.t[i]);
    series.load_factor.push(s.load_factor[i]);
    series.load_factor_goal.push(s.load_factor_goal[i]);
    series.position_error.push(s.position_error[i]);
    series.b1.push(s.r_body_error[i][0]);
    series.b2.push(s.r_body_error[i][1]);
    series.b3.push(s.r_body_error[i][2]);
  }
  view.seriesPoints = series.t.length;
  view.mode = k.mode;
  if (!view.modesSeen.includes(k.mode)) view.modesSeen.push(k.mode);
  view.primitive = k.primitive;
  const total = plan ? plan.primitives.length : 0;
  const note = plan && k.primitive_index < total ? plan.primitives[k.primitive_index].note : '';
  $('mode').textContent = k.mode + (k.trajectory_complete ? ' (plan complete)' : '');
  $('mode').className = k.mode === 'FAILSAFE' ? 'bad' : k.mode === 'TRACKING' ? 'ok' : 'warn';
  $('goal-t').textContent = `${k.goal_t.toFixed(2)} s` + (plan ? ` of ${plan.total_duration.toFixed(1)} s` : '');
  $('primitive').textContent = `${k.primitive_index + 1} / ${total}: ${k.primitive}`;
  $('primitive').title = note;
  $('load-factor').textContent = `${k.load_factor.toFixed(3)} flown, ${k.load_factor_goal.toFixed(3)} goal`;
  const d = k.r_body_error;
  $('drift').textContent = `${d[0].toFixed(2)} ${d[1].toFixed(2)} ${d[2].toFixed(2)} m`;
  $('chi-error').textContent = `${deg(k.chi_error)}°`;
  drawPlots();
}

// A line plot of `lines` ({values, color, label, dash}) against series.t on a 2-D canvas.
function plot(canvas, lines, guide) {
  const g = canvas.getContext('2d');
  const W = canvas.width, H = canvas.height, L = 44, R = 8, T = 8, B = 20;
  g.clearRect(0, 0, W, H);
  const t = series.t;
  if (t.length < 2) return 0;
  let lo = Infinity, hi = -Infinity;
  for (const l of lines) for (const v of l.values) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (guide !== undefined) { lo = Math.min(lo, guide); hi = Math.max(hi, guide); }
  if (hi - lo < 1e-6) { hi += 0.5; lo -= 0.5; }
  const pad = 0.05 * (hi - lo); lo -= pad; hi += pad;
  const t0 = t[0], t1 = t[t.length - 1];
  const x = (v) => L + (W - L - R) * (v - t0) / (t1 - t0);
  const y = (v) => T + (H - T - B) * (hi - v) / (hi - lo);
  g.strokeStyle = '#2e3440'; g.fillStyle = '#81a1c1'; g.font = '11px sans-serif';
  for (let i = 0; i <= 4; ++i) {
    const v = lo + (hi - lo) * i / 4;
    g.beginPath(); g.moveTo(L, y(v)); g.lineTo(W - R, y(v)); g.stroke();
    g.fillText(v.toFixed(2), 2, y(v) + 4);
  }
  g.fillText(`${(t1 - t0).toFixed(0)} s`, W - R - 30, H - 5);
  if (guide !== undefined) {
    g.setLineDash([4, 4]); g.strokeStyle = '#7b8594';
    g.beginPath(); g.moveTo(L, y(guide)); g.lineTo(W - R, y(guide)); g.stroke();
    g.setLineDash([]);
  }
  let drawn = 0, lx = L + 6;
  for (const l of lines) {
    g.strokeStyle = l.color; g.lineWidth = 1.4;
    g.beginPath();
    l.values.forEach((v, i) => (i ? g.lineTo(x(t[i]), y(v)) : g.moveTo(x(t[i]), y(v))));
    g.stroke();
    drawn += l.values.length;
    g.fillStyle = l.color; g.fillText(l.label, lx, T + 10); lx += g.measureText(l.label).width + 12;
  }
  g.lineWidth = 1;
  return drawn;
}

function drawPlots() {
  view.plottedLoadFactor = plot($('plot-load-factor'), [
    { values: series.load_factor, color: '#d08770', label: 'flown n' },
    { values: series.load_factor_goal, color: '#88c0d0', label: 'goal n*' }],
    plan ? plan.max_load_factor : undefined);
  view.plottedError = plot($('plot-error'), [
    { values: series.position_error, color: '#eceff4', label: '|r − r*|' },
    { values: series.b1, color: '#bf616a', label: 'b1' },
    { values: series.b2, color: '#a3be8c', label: 'b2' },
    { values: series.b3, color: '#b48ead', label: 'b3' }]);
}

// ---- health ---------------------------------------------------------------------------------
const services = new Map();  // service -> {data, heard (ms)}
function showHealth(h) {
  services.set(h.service, { data: h, heard: performance.now() });
  view.services = services.size;
  drawHealth();
}
function drawHealth() {
  const rows = [...services.values()].sort((a, b) => a.data.service.localeCompare(b.data.service));
  const now = performance.now();
  $('health').tBodies[0].innerHTML = rows.map(({ data, heard }) => {
    const age = (now - heard) / 1000;
    const lost = age > 3 * Math.max(data.period, 1);
    const cls = lost || data.state === 'ERROR' ? 'bad' : data.state === 'OK' ? 'ok' : 'warn';
    const esc = (s) => String(s).replace(/[&<>"]/g, (c) => `&#${c.charCodeAt(0)};`);
    return `<tr><td>${esc(data.service)}</td><td>${esc(data.host)}</td>` +
      `<td class="${cls}">${lost ? 'LOST' : data.state}</td><td>${age.toFixed(0)} s ago</td>` +
      `<td>${esc(data.last_error)}</td></tr>`;
  }).join('');
}
setInterval(drawHealth, 1000);

// ---- the live events --------------------------------------------------------------------------
const events = new EventSource('/events');
const on = (name, show) => events.addEventListener(name, (e) => {
  ++view.events;
  show(JSON.parse(e.data));
  dirty = true;
});
on('plan', showPlan);
on('state', showState);
on('tracking', showTracking);
on('health', showHealth);
on('reset', () => { view.flownPoints = 0; for (const key in series) series[key].length = 0; });
events.onopen = () => { $('connection').textContent = 'live'; $('connection').className = 'ok'; };
events.onerror = () => { $('connection').textContent = 'reconnecting'; $('connection').className = 'bad'; };

function frame() {
  if (renderer && dirty) {
    dirty = false;
    renderer.render(scene, camera);
    ++view.frames;
  }
  requestAnimationFrame(frame);
}
resize();
frame();
