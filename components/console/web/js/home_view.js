// The home-care scene's plan (docs/console.md, "Scenes"): the apartment from above — rooms,
// doorways (the front door marked), furniture (rest places lighter), forbidden zones (red while
// forbidden) — with the resident (true neck tag: a disc, flat when lying), the ultrasonic fix (a
// ring) and the robot (its heading and LED colour). Plan metres, y up.

const NS = 'http://www.w3.org/2000/svg';
const SCALE = 50;   // px per metre
const MARGIN = 0.3; // m around the apartment
const LED = { off: '#777', green: '#2e9d3a', yellow: '#d9c21c', orange: '#e88a18', red: '#d2281e' };

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

export class HomeView {
  /** @param {SVGSVGElement} svg */
  constructor(svg) { this.svg = svg; this.built = false; this.zones = []; }

  /** Plan coordinates (m, y up) → SVG user units. */
  toSvg(x, y) { return [(x + MARGIN) * SCALE, (this.depth + MARGIN - y) * SCALE]; }

  rect(r, attrs, parent) {
    const [x0, y1] = this.toSvg(r[0], r[3]);
    return el('rect', { x: x0, y: y1, width: (r[2] - r[0]) * SCALE, height: (r[3] - r[1]) * SCALE, ...attrs }, parent);
  }

  build(a) {
    this.depth = a.depth;
    const w = (a.width + 2 * MARGIN) * SCALE, h = (a.depth + 2 * MARGIN) * SCALE;
    this.svg.setAttribute('viewBox', `0 0 ${w} ${h}`);
    this.svg.setAttribute('width', w);
    this.svg.setAttribute('height', h);
    this.svg.dataset.widthM = a.width;
    this.svg.dataset.depthM = a.depth;
    this.svg.replaceChildren();
    const rooms = el('g', { class: 'rooms' }, this.svg);
    for (const room of a.rooms) {
      for (const p of room.parts) this.rect(p, { class: 'room', 'data-room': room.name }, rooms);
      const p = room.parts[0];
      const [tx, ty] = this.toSvg(p[0] + 0.15, p[3] - 0.35);
      el('text', { x: tx, y: ty, class: 'room-name' }, rooms).textContent = room.name;
    }
    for (const d of a.doorways) this.rect(d.rect, { class: d.front_door ? 'door front' : 'door' }, rooms);
    const furniture = el('g', { class: 'furniture' }, this.svg);
    for (const f of a.furniture) {
      this.rect(f.rect, { class: f.rest ? 'item rest' : 'item', 'data-name': f.name }, furniture);
    }
    const zones = el('g', { class: 'zones' }, this.svg);
    this.zones = a.zones.map((z) => this.rect(z.rect, { class: 'zone', 'data-zone': z.name, id: `zone-${z.name}` }, zones));
    this.fix = el('circle', { id: 'fix', r: 0.22 * SCALE, class: 'fix', visibility: 'hidden' }, this.svg);
    this.robot = el('g', { id: 'robot', visibility: 'hidden' }, this.svg);
    el('circle', { r: 0.22 * SCALE, class: 'robot-base' }, this.robot);
    el('line', { x1: 0, y1: 0, x2: 0.3 * SCALE, y2: 0, class: 'robot-heading' }, this.robot);
    this.led = el('circle', { r: 0.08 * SCALE, class: 'robot-led' }, this.robot);
    this.resident = el('ellipse', { id: 'resident', rx: 0.18 * SCALE, ry: 0.18 * SCALE, class: 'resident', visibility: 'hidden' }, this.svg);
    this.built = true;
  }

  update(state) {
    if (!this.built) this.build(state.apartment);
    state.apartment.zones.forEach((z, i) => this.zones[i]?.classList.toggle('active', z.active));
    const r = state.resident;
    if (r) {
      const [x, y] = this.toSvg(r.x, r.y);
      const lying = r.posture === 'lie';
      this.resident.setAttribute('cx', x);
      this.resident.setAttribute('cy', y);
      this.resident.setAttribute('rx', (lying ? 0.45 : 0.18) * SCALE);
      this.resident.setAttribute('ry', (lying ? 0.12 : 0.18) * SCALE);
      this.resident.dataset.posture = r.posture;
      this.resident.dataset.walking = r.walking ? '1' : '0';
      this.resident.dataset.x = r.x;
      this.resident.dataset.y = r.y;
      this.resident.setAttribute('visibility', 'visible');
    }
    if (state.fix) {
      const [x, y] = this.toSvg(state.fix.x, state.fix.y);
      this.fix.setAttribute('cx', x);
      this.fix.setAttribute('cy', y);
      this.fix.setAttribute('visibility', 'visible');
    }
    const b = state.robot;
    if (b) {
      const [x, y] = this.toSvg(b.x, b.y);
      this.robot.setAttribute('transform', `translate(${x} ${y}) rotate(${(-b.theta * 180) / Math.PI})`);
      this.led.setAttribute('fill', b.led_on ? LED[b.led] ?? '#777' : '#444');
      this.robot.dataset.led = b.led_on ? b.led : 'off';
      this.robot.setAttribute('visibility', 'visible');
    }
  }
}
