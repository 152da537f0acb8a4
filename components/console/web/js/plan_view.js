// The live plan view (dissertation Fig. 29): the room from above with the door, the chairs, the toy,
// the owner (blue), the stranger (magenta) and the dog as body + head + tail whose colour shows its
// anxiety (tan → red), with the trails of the current episode. Positions glide from one state to
// the next at the animation frame rate (≥ 20 updates/s on screen even at 10 world updates/s);
// when the run is paused they settle exactly on the latest state.

const NS = 'http://www.w3.org/2000/svg';
const SCALE = 70;        // px per metre
const MARGIN = 0.45;     // m around the room
const CORRIDOR = 1.9;    // m above the top wall (people waiting outside)
const TRAIL_POINTS = 4000;

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function mix(a, b, t) { return a + (b - a) * t; }

/** Anxiety 0 → tan, 1 → red. */
export function anxietyColour(a) {
  const t = Math.max(0, Math.min(1, a));
  const r = Math.round(mix(200, 208, t)), g = Math.round(mix(160, 32, t)), b = Math.round(mix(100, 32, t));
  return `rgb(${r},${g},${b})`;
}

export class PlanView {
  /** @param {SVGSVGElement} svg @param {(person: string, x: number, y: number, final: boolean) => void} onDrag */
  constructor(svg, onDrag) {
    this.svg = svg;
    this.onDrag = onDrag;
    this.room = null;
    this.entities = {};   // id → {shown: {x,y,…}, from, to, at}
    this.interval = 100;  // ms between states (measured)
    this.lastStateAt = 0;
    this.episode = null;
    this.draggable = new Set();
    this.dragging = null;
    this.frames = 0;
    requestAnimationFrame((t) => this.animate(t));
  }

  /** Room coordinates (m, y up) → SVG user units. */
  toSvg(x, y) {
    return [(x + MARGIN) * SCALE, (this.room.depth + CORRIDOR - y) * SCALE];
  }

  fromClient(clientX, clientY) {
    const p = this.svg.createSVGPoint();
    p.x = clientX; p.y = clientY;
    const q = p.matrixTransform(this.svg.getScreenCTM().inverse());
    return [q.x / SCALE - MARGIN, this.room.depth + CORRIDOR - q.y / SCALE];
  }

  build(room) {
    this.room = room;
    const w = (room.width + 2 * MARGIN) * SCALE, h = (room.depth + CORRIDOR + MARGIN) * SCALE;
    this.svg.setAttribute('viewBox', `0 0 ${w} ${h}`);
    this.svg.setAttribute('width', w);
    this.svg.setAttribute('height', h);
    this.svg.replaceChildren();
    const [x0, y0] = this.toSvg(0, room.depth), [x1, y1] = this.toSvg(room.width, 0);
    const wall = room.wall * SCALE;
    el('rect', { id: 'room', x: x0, y: y0, width: x1 - x0, height: y1 - y0, fill: '#fffdf6',
                 'data-width-m': room.width, 'data-depth-m': room.depth }, this.svg);
    const walls = el('g', { stroke: '#555', 'stroke-width': wall, fill: 'none' }, this.svg);
    const [dl] = this.toSvg(room.door_x - room.door_width / 2, 0), [dr] = this.toSvg(room.door_x + room.door_width / 2, 0);
    el('path', { d: `M${dl},${y0 - wall / 2} H${x0 - wall / 2} V${y1 + wall / 2} H${x1 + wall / 2} V${y0 - wall / 2} H${dr}` }, walls);
    el('line', { id: 'door', x1: dl, y1: y0 - wall / 2, x2: dr, y2: y0 - wall / 2, stroke: '#b58b4c', 'stroke-width': 3,
                 'stroke-dasharray': '4 3' }, this.svg);
    for (const [name, c] of [['owner_chair', room.owner_chair], ['stranger_chair', room.stranger_chair]]) {
      const [cx, cy] = this.toSvg(c[0], c[1]);
      el('rect', { class: 'chair', id: name, x: cx - 0.25 * SCALE, y: cy - 0.25 * SCALE, width: 0.5 * SCALE,
                   height: 0.5 * SCALE, fill: '#e9e1cf', stroke: '#a99b7c' }, this.svg);
    }
    this.trails = {
      dog: el('polyline', { id: 'trail-dog', fill: 'none', stroke: '#333', 'stroke-width': 1.2, opacity: 0.6 }, this.svg),
      owner: el('polyline', { id: 'trail-owner', fill: 'none', stroke: '#1f5fd6', 'stroke-width': 1.2,
                              'stroke-dasharray': '5 4', opacity: 0.7 }, this.svg),
      stranger: el('polyline', { id: 'trail-stranger', fill: 'none', stroke: '#c026b8', 'stroke-width': 1.2,
                                 'stroke-dasharray': '5 4', opacity: 0.7 }, this.svg),
    };
    this.trailPoints = { dog: [], owner: [], stranger: [] };
    this.target = el('circle', { id: 'drag-target', r: 6, fill: 'none', stroke: '#000', 'stroke-dasharray': '2 2',
                                 visibility: 'hidden' }, this.svg);
    this.toy = el('circle', { id: 'toy', r: room.toy_radius * SCALE * 1.4, fill: '#3aa14a', stroke: '#1d5e27' }, this.svg);
    this.people = {};
    for (const who of ['owner', 'stranger']) {
      const g = el('g', { id: who, class: 'person', 'data-person': who }, this.svg);
      el('circle', { class: 'body', r: room.human_radius * SCALE, fill: who === 'owner' ? '#1f5fd6' : '#c026b8', 'fill-opacity': 0.85 }, g);
      el('line', { class: 'facing', x1: 0, y1: 0, x2: room.human_radius * SCALE, y2: 0, stroke: '#fff', 'stroke-width': 3 }, g);
      el('circle', { class: 'held', r: room.human_radius * SCALE + 5, fill: 'none', stroke: '#000',
                     'stroke-width': 2, 'stroke-dasharray': '3 3', visibility: 'hidden' }, g);
      const label = el('text', { class: 'label', y: -room.human_radius * SCALE - 8, 'text-anchor': 'middle',
                                 'font-size': 12 }, g);
      label.textContent = who;
      g.addEventListener('pointerdown', (e) => this.startDrag(who, e));
      this.people[who] = g;
    }
    const dog = el('g', { id: 'dog' }, this.svg);
    this.dogTail = el('line', { id: 'dog-tail', x1: 0, y1: 0, x2: 0, y2: 0, stroke: '#6b4a1c', 'stroke-width': 4,
                                'stroke-linecap': 'round' }, dog);
    this.dogBody = el('circle', { id: 'dog-body', cx: 0, cy: 0, r: room.dog_radius * SCALE, fill: anxietyColour(0),
                                  stroke: '#553', 'stroke-width': 1.5 }, dog);
    this.dogHead = el('circle', { id: 'dog-head', r: room.dog_radius * SCALE * 0.45, fill: '#553' }, dog);
    this.dog = dog;
    this.svg.addEventListener('pointermove', (e) => this.moveDrag(e));
    this.svg.addEventListener('pointerup', (e) => this.endDrag(e));
    this.svg.addEventListener('pointercancel', (e) => this.endDrag(e));
  }

  /** The people this client holds may be dragged. */
  setDraggable(people) { this.draggable = new Set(people); }

  startDrag(who, e) {
    if (!this.draggable.has(who)) return;
    e.preventDefault();
    this.svg.setPointerCapture(e.pointerId);
    this.dragging = { who, lastSent: 0 };
  }

  moveDrag(e) {
    if (!this.dragging) return;
    const [x, y] = this.fromClient(e.clientX, e.clientY);
    const [sx, sy] = this.toSvg(x, y);
    this.target.setAttribute('cx', sx); this.target.setAttribute('cy', sy);
    this.target.setAttribute('visibility', 'visible');
    const now = performance.now();
    if (now - this.dragging.lastSent > 120) {  // ≈ 8 walk targets per second while dragging
      this.dragging.lastSent = now;
      this.onDrag(this.dragging.who, x, y, false);
    }
  }

  endDrag(e) {
    if (!this.dragging) return;
    const [x, y] = this.fromClient(e.clientX, e.clientY);
    this.onDrag(this.dragging.who, x, y, true);
    this.dragging = null;
    setTimeout(() => this.target.setAttribute('visibility', 'hidden'), 800);
  }

  /** A new state from the console. */
  update(state) {
    if (!this.room) this.build(state.room);
    const now = performance.now();
    if (this.lastStateAt) this.interval = Math.max(30, Math.min(200, 0.8 * this.interval + 0.2 * (now - this.lastStateAt)));
    this.lastStateAt = now;
    if (state.episode !== this.episode) {
      this.episode = state.episode;
      for (const k of Object.keys(this.trailPoints)) { this.trailPoints[k] = []; this.trails[k].points.clear(); }
    }
    if (!state.dog) return;
    const set = (id, to) => {
      const e = this.entities[id];
      if (!e) { this.entities[id] = { shown: { ...to }, from: { ...to }, to, at: now }; return; }
      e.from = { ...e.shown }; e.to = to; e.at = now; e.done = false;
    };
    set('dog', { x: state.dog.x, y: state.dog.y, heading: state.dog.heading, gaze: state.dog.gaze });
    set('owner', { x: state.owner.x, y: state.owner.y, heading: state.owner.heading });
    set('stranger', { x: state.stranger.x, y: state.stranger.y, heading: state.stranger.heading });
    set('toy', { x: state.toy.x, y: state.toy.y });
    this.dogBody.setAttribute('fill', anxietyColour(state.dog.anxiety));
    this.dog.dataset.anxiety = state.dog.anxiety.toFixed(3);
    this.tail = { length: state.dog.tail_length, rate: state.dog.tail_rate };
    for (const who of ['owner', 'stranger']) {
      const g = this.people[who];
      const held = state.claims?.[who];
      g.querySelector('.held').setAttribute('visibility', held ? 'visible' : 'hidden');
      g.querySelector('.label').textContent = held ? `${who} · ${held.name}` : who;
      g.setAttribute('opacity', state[who].in_room ? 1 : 0.45);
      g.classList.toggle('draggable', this.draggable.has(who));
    }
    const addTrail = (id, p, inRoom) => {
      const pts = this.trailPoints[id];
      if (!inRoom) return;
      const last = pts[pts.length - 1];
      if (last && Math.hypot(last[0] - p.x, last[1] - p.y) < 0.02) return;
      pts.push([p.x, p.y]);
      // Append to the polyline's point list: constant work per state, however long the trail.
      const list = this.trails[id].points;
      const q = this.svg.createSVGPoint();
      [q.x, q.y] = this.toSvg(p.x, p.y);
      list.appendItem(q);
      if (pts.length > TRAIL_POINTS) { pts.shift(); list.removeItem(0); }
    };
    addTrail('dog', state.dog, true);
    addTrail('owner', state.owner, state.owner.in_room);
    addTrail('stranger', state.stranger, state.stranger.in_room);
    this.svg.dataset.time = state.time.toFixed(2);
  }

  animate(t) {
    requestAnimationFrame((tt) => this.animate(tt));
    if (!this.room) return;
    const now = performance.now();
    // Nothing moves (paused, or every entity at its latest state and the tail still): no DOM work.
    const moving = Object.values(this.entities).some((e) => !e.done);
    if (!moving && !(this.tail && this.tail.rate > 0)) return;
    this.frames += 1;
    for (const [id, e] of Object.entries(this.entities)) {
      const a = Math.min(1, (now - e.at) / this.interval);
      e.done = a >= 1;  // drawn at the latest state itself
      e.shown = { x: mix(e.from.x, e.to.x, a), y: mix(e.from.y, e.to.y, a),
                  heading: e.to.heading, gaze: e.to.gaze };
      const [sx, sy] = this.toSvg(e.shown.x, e.shown.y);
      if (id === 'dog') this.placeDog(sx, sy, e.shown, t);
      else if (id === 'toy') { this.toy.setAttribute('cx', sx); this.toy.setAttribute('cy', sy); }
      else {
        const g = this.people[id];
        g.setAttribute('transform', `translate(${sx.toFixed(2)},${sy.toFixed(2)})`);
        g.querySelector('.facing').setAttribute('transform', `rotate(${(-e.shown.heading * 180 / Math.PI).toFixed(1)})`);
      }
    }
  }

  placeDog(sx, sy, s, t) {
    const r = this.room.dog_radius * SCALE;
    this.dog.setAttribute('transform', `translate(${sx.toFixed(2)},${sy.toFixed(2)})`);
    this.dog.dataset.x = s.x.toFixed(3); this.dog.dataset.y = s.y.toFixed(3);
    // head: towards the gaze, on the body's rim (SVG y points down)
    this.dogHead.setAttribute('cx', (Math.cos(s.gaze) * r).toFixed(2));
    this.dogHead.setAttribute('cy', (-Math.sin(s.gaze) * r).toFixed(2));
    // tail: opposite the heading; longer when high, wagging at its rate
    const tail = this.tail ?? { length: 0.5, rate: 0 };
    const wag = 0.5 * Math.sin(2 * Math.PI * tail.rate * t / 1000) * Math.min(1, tail.rate / 2);
    const back = s.heading + Math.PI + wag;
    const len = r * (0.6 + 1.0 * tail.length);
    this.dogTail.setAttribute('x2', (Math.cos(back) * (r + len)).toFixed(2));
    this.dogTail.setAttribute('y2', (-Math.sin(back) * (r + len)).toFixed(2));
  }
}
