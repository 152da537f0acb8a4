// The live panels: automaton states as vertical bars, the observer's class and running seconds,
// the event log, the running profile, the recordings.

const CLASSES = ['playing', 'door', 'exploring', 'passive'];
const MAX_EVENTS = 300;

function text(tag, content, cls) {
  const e = document.createElement(tag);
  e.textContent = content;
  if (cls) e.className = cls;
  return e;
}

export class AutomatonBars {
  constructor(root) { this.root = root; this.bars = new Map(); }
  update(states) {
    for (const { name, value } of states) {
      let bar = this.bars.get(name);
      if (!bar) {
        bar = document.createElement('div');
        bar.className = 'bar';
        bar.dataset.name = name;
        bar.title = name;
        const v = text('span', '', 'value');
        const track = document.createElement('div'); track.className = 'track';
        const fill = document.createElement('div'); fill.className = 'fill';
        track.appendChild(fill);
        bar.append(v, track, text('span', name.replace(/^Dog/, ''), 'name'));
        this.root.appendChild(bar);
        this.bars.set(name, bar);
      }
      bar.dataset.value = value.toFixed(3);
      bar.querySelector('.value').textContent = value.toFixed(2);
      bar.querySelector('.fill').style.height = `${Math.round(Math.max(0, Math.min(1, value)) * 100)}%`;
    }
  }
}

export class ObserverPanel {
  constructor(root, episodeLabel) {
    this.root = root;
    this.episodeLabel = episodeLabel;
    this.current = text('div', '–', 'current');
    this.contact = text('div', '', 'contact');
    root.append(this.current, this.contact);
    this.rows = {};
    for (const c of CLASSES) {
      const row = document.createElement('div');
      row.className = 'cls'; row.dataset.cls = c;
      const meterWrap = document.createElement('div');
      const meter = document.createElement('div'); meter.className = 'meter';
      meterWrap.appendChild(meter);
      row.append(text('span', c), meterWrap, text('span', '0.0 s', 'secs'));
      root.appendChild(row);
      this.rows[c] = row;
    }
  }
  update(observer, phase) {
    this.current.textContent = observer.class;
    this.current.dataset.cls = observer.class;
    this.episodeLabel.textContent = `episode ${observer.episode} · ${phase}`;
    const contacts = [observer.contact_owner && 'owner', observer.contact_stranger && 'stranger'].filter(Boolean);
    this.contact.textContent = `contact: ${contacts.length ? contacts.join(', ') : 'none'}`;
    const total = Math.max(1, ...CLASSES.map((c) => observer.seconds[c] ?? 0));
    for (const c of CLASSES) {
      const s = observer.seconds[c] ?? 0;
      const row = this.rows[c];
      row.classList.toggle('active', c === observer.class);
      row.querySelector('.secs').textContent = `${s.toFixed(1)} s`;
      row.querySelector('.meter').style.width = `${Math.round((100 * s) / total)}%`;
    }
  }
}

export class EventLog {
  constructor(root) { this.root = root; }
  add(e) {
    const li = document.createElement('li');
    li.dataset.kind = e.kind;
    li.append(text('span', `${e.time.toFixed(1)} s`, 't'), document.createTextNode(e.text));
    this.root.prepend(li);
    while (this.root.children.length > MAX_EVENTS) this.root.lastElementChild.remove();
  }
}
