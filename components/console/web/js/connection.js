// The console's WebSocket: connects (with the page's token), reconnects after a loss, and hands
// every message to the page. Text messages are JSON ({"type": "hello"|"state"|"event"|"ack"|
// "error"|"pong", …}); binary messages are the arena camera's latest JPEG frame.

/** The access token of this page: the `token` query parameter (the server also set it as a cookie). */
export function pageToken() {
  return new URLSearchParams(window.location.search).get('token') ?? '';
}

/** Adds the token to an API path when the page has one. */
export function withToken(path) {
  const token = pageToken();
  return token ? `${path}${path.includes('?') ? '&' : '?'}token=${encodeURIComponent(token)}` : path;
}

export class Connection {
  /**
   * @param {{onMessage: (msg: object) => void, onFrame: (blob: Blob) => void,
   *          onStatus: (connected: boolean, why: string) => void}} handlers
   */
  constructor(handlers) {
    this.handlers = handlers;
    this.socket = null;
    this.retryMs = 500;
    // Latency of state messages (DDS source time stamp → here), for the benchmark and the status line.
    this.stats = { states: 0, latenciesMs: [] };
    this.connect();
  }

  connect() {
    const scheme = window.location.protocol === 'https:' ? 'wss' : 'ws';
    const socket = new WebSocket(`${scheme}://${window.location.host}${withToken('/ws')}`);
    socket.binaryType = 'blob';
    socket.onopen = () => { this.retryMs = 500; this.handlers.onStatus(true, 'connected'); };
    socket.onclose = (e) => {
      this.handlers.onStatus(false, e.code === 1006 ? 'connection refused or lost' : `closed (${e.code})`);
      this.socket = null;
      setTimeout(() => this.connect(), this.retryMs);
      this.retryMs = Math.min(this.retryMs * 2, 5000);
    };
    socket.onmessage = (e) => {
      if (typeof e.data !== 'string') { this.handlers.onFrame(e.data); return; }
      let msg;
      try { msg = JSON.parse(e.data); } catch { return; }
      if (msg.type === 'state' || (msg.type === 'hello' && msg.state)) this.noteLatency(msg.state ?? msg);
      this.handlers.onMessage(msg);
    };
    this.socket = socket;
  }

  noteLatency(state) {
    if (!state.source_ns) return;
    const nowNs = (performance.timeOrigin + performance.now()) * 1e6;
    this.stats.states += 1;
    if (this.stats.latenciesMs.length < 100000) this.stats.latenciesMs.push((nowNs - state.source_ns) / 1e6);
  }

  /** Sends one command ({cmd: …}); false when not connected. */
  send(command) {
    if (!this.socket || this.socket.readyState !== WebSocket.OPEN) return false;
    this.socket.send(JSON.stringify(command));
    return true;
  }
}
