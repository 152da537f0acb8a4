// The operator console page: connects, shows the live state, and turns the operator's input into
// commands (docs/console.md). Viewers see everything but their controls are disabled (the server
// refuses their commands anyway).
import { Connection, withToken } from './connection.js';
import { PlanView } from './plan_view.js';
import { AutomatonBars, EventLog, ObserverPanel } from './panels.js';
import { HomeView } from './home_view.js';

const $ = (id) => document.getElementById(id);
const KEYS = { s: 'sit', p: 'pet', g: 'play', t: 'throw', l: 'leave', e: 'enter', x: 'passive' };

const page = {
  client: null, role: 'viewer', name: '', held: [], selected: null, lastState: null, frameUrl: null,
};

const plan = new PlanView($('plan'), (person, x, y) => send({ cmd: 'move', person, x, y }));
const bars = new AutomatonBars($('automaton'));
const observer = new ObserverPanel($('observer'), $('observer-episode'));
const events = new EventLog($('events'));
const home = new HomeView($('home-plan'));
const TITLES = { sst: 'ethoarena · Strange Situation Test', homecare: 'ethoarena · Home care' };

const connection = new Connection({
  onStatus(connected, why) {
    $('status').textContent = why;
    $('status').className = `status ${connected ? 'ok' : 'bad'}`;
    if (!connected) document.body.dataset.connected = '0';
  },
  onFrame(blob) {
    const url = URL.createObjectURL(blob);
    $('frame').src = url;
    if (page.frameUrl) URL.revokeObjectURL(page.frameUrl);
    page.frameUrl = url;
  },
  onMessage(msg) {
    switch (msg.type) {
      case 'hello':
        page.client = msg.client; page.role = msg.role; page.name = msg.name;
        $('identity').textContent = `${msg.name} (${msg.role})`;
        document.body.classList.toggle('viewer', msg.role !== 'operator');
        document.body.dataset.role = msg.role;
        document.body.dataset.connected = '1';
        $('events').replaceChildren();
        for (const e of msg.events) events.add(e);
        showState(msg.state);
        break;
      case 'state': showState(msg); break;
      case 'event': events.add(msg); break;
      case 'error': note(`✗ ${msg.message}`, true); break;
      case 'ack': note(`✓ ${msg.message}`, false); break;
      default: break;
    }
  },
});
// For scripts and the benchmark: the page's connection statistics.
window.ethoarenaConsole = { stats: connection.stats, plan, connection, send: (command) => send(command) };

function send(command) {
  if (page.role !== 'operator') { note('viewers cannot send commands', true); return; }
  connection.send(command);
}

function note(message, bad) {
  const s = $('run');
  s.textContent = message;
  s.className = `run ${bad ? 'bad' : ''}`;
}

// The scene (the run's, in every state) picks the panels: SST or home care.
function showScene(scene) {
  if (document.body.dataset.scene === scene) return;
  document.body.dataset.scene = scene;
  $('title').textContent = TITLES[scene] ?? `ethoarena · ${scene}`;
}

function showHome(state) {
  home.update(state);
  const operator = page.role === 'operator';
  const r = state.resident;
  $('home-info').textContent = `${state.clock} · ${state.phase}`;
  $('resident-info').textContent = r
    ? `Resident: ${r.posture}${r.walking ? ', walking' : ''} in the ${r.room || '?'} (${r.doing}) at (${r.x.toFixed(2)}, ${r.y.toFixed(2)}, ${r.z.toFixed(2)}) m`
    : 'Resident: not seen yet';
  const a = state.alert;
  const alert = $('alert');
  alert.dataset.level = a ? a.level : 'none';  // 'none': closed
  alert.dataset.id = a ? a.id : 0;
  alert.textContent = a
    ? `Alert ${a.id}: ${a.level} · ${a.reason} · ${a.room}${a.zone ? ` · ${a.zone}` : ''}${a.acknowledged ? ' · acknowledged' : ''} — ${a.text}`
    : 'no alert';
  const b = state.robot;
  $('robot-info').textContent = b
    ? `Robot at (${b.x.toFixed(2)}, ${b.y.toFixed(2)}) m · alert device: LED ${b.led_on ? b.led : 'off'}, ears ${b.left_ear_deg.toFixed(0)}° / ${b.right_ear_deg.toFixed(0)}°${b.speech ? ` · says “${b.speech}”` : ''}`
    : '';
  for (const btn of document.querySelectorAll('#incidents button')) btn.disabled = !operator;
  const acks = $('acks');
  if (acks.children.length !== state.acks.length) {
    acks.replaceChildren(...state.acks.map((k) => {
      const li = document.createElement('li');
      li.textContent = `alert ${k.id} by ${k.by} at ${k.time.toFixed(1)} s`;
      return li;
    }));
  }
}

function showState(state) {
  page.lastState = state;
  showScene(state.scene ?? 'sst');
  if (state.scene === 'homecare') { showHome(state); return; }
  plan.update(state);
  const held = ['owner', 'stranger'].filter((p) => state.claims?.[p]?.client === page.client);
  page.held = held;
  if (!held.includes(page.selected)) page.selected = held[held.length - 1] ?? null;
  plan.setDraggable(held);
  bars.update(state.automaton ?? []);
  if (state.observer) observer.update(state.observer, state.phase);
  $('plan-info').textContent = `t = ${state.time.toFixed(1)} s · episode ${state.episode} · ${state.phase}` +
    (state.clock?.paused ? ' · paused' : '') + (state.clock && state.clock.speed !== 1 ? ` · × ${state.clock.speed}` : '');
  if (state.frame) $('frame-info').textContent = `t = ${state.frame.time.toFixed(1)} s`;
  const operator = page.role === 'operator';
  for (const p of ['owner', 'stranger']) {
    const h = state.claims?.[p];
    const mine = h && h.client === page.client;
    const btn = $(`take-${p}`);
    btn.textContent = mine ? 'Release' : 'Take over';
    btn.disabled = !operator || (h && !mine);
    btn.dataset.held = mine ? 'me' : h ? 'other' : 'none';
    const mode = state.devices?.[p]?.mode ?? '?';
    $(`holder-${p}`).textContent = h ? `held by ${h.name}${mine ? ' (you)' : ''} · ${mode}` : `free · ${mode}`;
  }
  for (const b of document.querySelectorAll('#actions button')) b.disabled = !operator || held.length === 0;
  for (const id of ['pause', 'resume', 'step', 'speed', 'record-start', 'record-stop', 'anxiety', 'acceptance',
                    'attachment', 'profile-file']) $(id).disabled = !operator;
  $('pause').disabled = !operator || state.clock?.paused;
  $('resume').disabled = !operator || !state.clock?.paused;
  $('step').disabled = !operator || !state.clock?.paused;
  if (state.profile?.anxiety !== undefined) {
    const p = state.profile;
    $('running-profile').textContent =
      `${p.name}: anxiety ${p.anxiety.toFixed(2)}, acceptance ${p.acceptance.toFixed(2)}, attachment ${p.attachment.toFixed(2)}`;
    $('running-profile').dataset.anxiety = p.anxiety;
    if (!page.profileSeeded) {  // the sliders start at what the dog runs
      page.profileSeeded = true;
      for (const k of ['anxiety', 'acceptance', 'attachment']) { $(k).value = p[k]; $(`${k}-value`).textContent = p[k].toFixed(2); }
    }
  }
  const rec = state.recording ?? { on: false, files: [] };
  $('record-status').textContent = rec.on ? `recording… ${rec.records} samples on disk` : '';
  $('record-start').disabled = !operator || rec.on;
  $('record-stop').disabled = !operator || !rec.on;
  const list = $('recordings');
  if (list.children.length !== rec.files.length) {
    list.replaceChildren(...rec.files.map((f) => {
      const li = document.createElement('li');
      const a = document.createElement('a');
      a.href = withToken(`/api/recordings/${encodeURIComponent(f)}`); a.textContent = f; a.download = f;
      li.appendChild(a);
      return li;
    }));
  }
}

// ---- controls -------------------------------------------------------------------------------------
for (const b of document.querySelectorAll('#incidents button')) {
  b.addEventListener('click', () => send({ cmd: 'incident', kind: b.dataset.incident }));
}
for (const id of ['pause', 'resume', 'step']) $(id).addEventListener('click', () => send({ cmd: id }));
$('speed').addEventListener('change', (e) => send({ cmd: 'speed', value: Number(e.target.value) }));
for (const p of ['owner', 'stranger']) {
  $(`take-${p}`).addEventListener('click', (e) => {
    send({ cmd: e.target.dataset.held === 'me' ? 'release' : 'take', person: p });
  });
}
for (const b of document.querySelectorAll('#actions button')) {
  b.addEventListener('click', () => { if (page.selected) send({ cmd: 'act', person: page.selected, action: b.dataset.action }); });
}
document.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
  const action = KEYS[e.key];
  if (action && page.selected) send({ cmd: 'act', person: page.selected, action });
});

function sendProfile() {
  send({ cmd: 'profile', anxiety: Number($('anxiety').value), acceptance: Number($('acceptance').value),
         attachment: Number($('attachment').value) });
}
let profileTimer = null;
for (const k of ['anxiety', 'acceptance', 'attachment']) {
  $(k).addEventListener('input', () => {
    $(`${k}-value`).textContent = Number($(k).value).toFixed(2);
    if (!profileTimer) profileTimer = setTimeout(() => { profileTimer = null; sendProfile(); }, 60);
  });
  $(k).addEventListener('change', sendProfile);
}
$('record-start').addEventListener('click', () => send({ cmd: 'record', on: true }));
$('record-stop').addEventListener('click', () => send({ cmd: 'record', on: false }));

fetch(withToken('/api/profiles')).then((r) => (r.ok ? r.json() : [])).then((profiles) => {
  for (const p of profiles) {
    const o = document.createElement('option');
    o.value = p.file; o.textContent = `${p.name} (${p.file})`;
    o.dataset.values = JSON.stringify(p);
    $('profile-file').appendChild(o);
  }
}).catch(() => {});
$('profile-file').addEventListener('change', (e) => {
  const o = e.target.selectedOptions[0];
  if (!o?.dataset.values) return;
  const p = JSON.parse(o.dataset.values);
  for (const k of ['anxiety', 'acceptance', 'attachment']) { $(k).value = p[k]; $(`${k}-value`).textContent = p[k].toFixed(2); }
  sendProfile();
});
