// Driving input: held keys (W/S forward/back, A/D sideways, Q/E turn), the on-screen joystick
// (forward/back and sideways) and a gamepad (the Gamepad API: left stick forward/sideways,
// right stick x turn). Each gives axes in -1..1 of the controller's speed limits; they add, and
// the sum is clamped. Keys are dropped when the window loses focus, so a key released in
// another window does not stay held.
const KEYS = { w: [0, 1], s: [0, -1], a: [1, 1], d: [1, -1], q: [2, 1], e: [2, -1] };
const DEADZONE = 0.15;

export class DriveInput {
  constructor(joystick, knob, onChange) {
    this.held = new Set();
    this.stick = [0, 0];
    this.pad = [0, 0, 0];
    this.onChange = onChange;
    this.enabled = true;
    window.addEventListener('keydown', (e) => {
      if (e.target && e.target.tagName === 'SELECT') return;
      const k = e.key.toLowerCase();
      if (k in KEYS) {
        e.preventDefault();
        if (!this.held.has(k)) { this.held.add(k); this.onChange('key'); }
      } else if (k === ' ') {
        e.preventDefault();
        this.held.clear(); this.stick = [0, 0]; this.onChange('stop');
      }
    });
    window.addEventListener('keyup', (e) => {
      const k = e.key.toLowerCase();
      if (this.held.delete(k)) this.onChange('key');
    });
    window.addEventListener('blur', () => { if (this.held.size) { this.held.clear(); this.onChange('blur'); } });
    this._joystick(joystick, knob);
  }

  _joystick(el, knob) {
    let active = null;
    const move = (e) => {
      const r = el.getBoundingClientRect();
      const cx = r.left + r.width / 2, cy = r.top + r.height / 2, R = r.width / 2;
      let dx = (e.clientX - cx) / R, dy = (e.clientY - cy) / R;
      const n = Math.hypot(dx, dy);
      if (n > 1) { dx /= n; dy /= n; }
      knob.style.left = `${(dx + 1) * R - 20}px`; knob.style.top = `${(dy + 1) * R - 20}px`;
      this.stick = [-dy, -dx]; // up is forward, left is +y (sideways left)
      this.onChange('stick');
    };
    el.addEventListener('pointerdown', (e) => { active = e.pointerId; el.setPointerCapture(e.pointerId); move(e); });
    el.addEventListener('pointermove', (e) => { if (e.pointerId === active) move(e); });
    const end = (e) => {
      if (e.pointerId !== active) return;
      active = null; this.stick = [0, 0];
      knob.style.left = '40px'; knob.style.top = '40px';
      this.onChange('stick');
    };
    el.addEventListener('pointerup', end);
    el.addEventListener('pointercancel', end);
  }

  // polled once a frame: a gamepad's axes change without events
  pollGamepad() {
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    let pad = null;
    for (const p of pads) if (p && p.connected) { pad = p; break; }
    const dz = (v) => (Math.abs(v) < DEADZONE ? 0 : v);
    const next = pad ? [-dz(pad.axes[1] || 0), -dz(pad.axes[0] || 0), -dz(pad.axes[2] || 0)] : [0, 0, 0];
    if (next.some((v, i) => v !== this.pad[i])) { this.pad = next; this.onChange('gamepad'); }
    return pad ? pad.id : null;
  }

  axes() {
    const a = [this.stick[0] + this.pad[0], this.stick[1] + this.pad[1], this.pad[2]];
    for (const k of this.held) { const [i, s] = KEYS[k]; a[i] += s; }
    return a.map((v) => Math.max(-1, Math.min(1, v)));
  }

  clear() { this.held.clear(); this.stick = [0, 0]; }
}
