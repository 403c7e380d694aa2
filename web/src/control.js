// Who may drive (docs/serve.md, "Security"): the WebSocket's address with the page's token, and
// the banner saying whether this tab drives the robot or watches another tab drive it.
//
// The server lets one tab drive at a time: the first to send a driving command while nobody
// drives, or the one that presses "Take control" (the tab that drove then watches, and the
// velocity it held falls to zero). It says who drives in a `control` message to every tab; a
// watching tab does not send driving commands (the server would refuse them), it says so in
// the banner instead.

export const DRIVING = new Set(['velocity', 'pose', 'gait', 'step_height', 'cycle_time', 'configure', 'record']);

// the token of the URL the server printed (beyond loopback), kept for every reconnection even
// if the address bar changes
const TOKEN = new URLSearchParams(location.search).get('token');

export function socketUrl() {
  const q = TOKEN ? `?token=${encodeURIComponent(TOKEN)}` : '';
  return `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws${q}`;
}

const STYLE = `
#control { margin: 0 0 8px; padding: 6px 8px; border-radius: 4px; display: flex; gap: 8px;
  align-items: center; justify-content: space-between; font-weight: 600; }
#control[hidden] { display: none; }
#control.drive { background: #1e5f2e; color: #fff; }
#control.watch { background: #8a5a00; color: #fff; }
#control.free { background: #444; color: #fff; }
#control.flash { outline: 3px solid #ffcc33; }
#control button { font-weight: 600; }
`;

export class Control {
  constructor(panel, onTake) {
    const style = document.createElement('style');
    style.textContent = STYLE;
    document.head.appendChild(style);
    this.el = document.createElement('div');
    this.el.id = 'control';
    this.el.hidden = true;
    this.el.setAttribute('role', 'status');
    this.text = document.createElement('span');
    this.text.id = 'control-text';
    this.button = document.createElement('button');
    this.button.id = 'take-control';
    this.button.type = 'button';
    this.button.textContent = 'Take control';
    this.button.addEventListener('click', () => onTake());
    this.el.append(this.text, this.button);
    const title = panel.querySelector('h1');
    panel.insertBefore(this.el, title ? title.nextSibling : panel.firstChild);
    this.state = null; // the server's last `control` message (null: not told, or disconnected)
    this.flashUntil = 0;
  }

  get youDrive() { return !!(this.state && this.state.you_drive); }

  // another tab drives: this one's driving commands are not sent
  get watching() { return !!(this.state && this.state.driver !== null && !this.state.you_drive); }

  update(msg) {
    this.state = msg;
    this.el.hidden = msg === null;
    if (msg === null) return;
    const kind = msg.you_drive ? 'drive' : msg.driver !== null ? 'watch' : 'free';
    this.el.className = kind;
    this.el.dataset.state = kind;
    this.text.textContent = msg.you_drive ? `you drive (${msg.you})`
      : msg.driver !== null ? `watching: another tab drives (${msg.driver})`
        : 'nobody drives: your first command takes control';
    this.button.hidden = msg.you_drive;
  }

  // a driving command this tab did not send because another tab drives
  refused() {
    this.el.classList.add('flash');
    clearTimeout(this.flashTimer);
    this.flashTimer = setTimeout(() => this.el.classList.remove('flash'), 600);
  }
}
