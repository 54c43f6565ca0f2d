// flapsim view's page: shows the session's latest frame (long-polled from /frame) and posts the pointer,
// wheel and keyboard events on it to /events, in image pixels. Every request carries the page's token.
"use strict";
(() => {
  const token = new URLSearchParams(location.search).get("token") || "";
  const img = document.getElementById("frame");
  const status = document.getElementById("status");
  const q = (path, extra) => path + "?token=" + encodeURIComponent(token) + (extra || "");
  let frameId = 0, pending = [], sending = false;
  // The frame's size in image pixels, kept from the last frame that loaded: while the next one loads the
  // img's naturalWidth can be 0, which would put every event at (0, 0).
  let frameWidth = 0, frameHeight = 0;

  async function poll() {
    for (;;) {
      try {
        const r = await fetch(q("/frame", "&after=" + frameId), { cache: "no-store" });
        if (r.status === 200) {
          frameId = Number(r.headers.get("X-Frame"));
          const url = URL.createObjectURL(await r.blob());
          img.onload = () => {
            frameWidth = img.naturalWidth;
            frameHeight = img.naturalHeight;
            URL.revokeObjectURL(url);
          };
          img.src = url;
          img.dataset.frame = String(frameId);
          img.dataset.run = r.headers.get("X-Run") || "";
          status.textContent = "frame " + frameId + " · run " + img.dataset.run;
        } else if (r.status !== 204) {
          status.textContent = "server answered " + r.status;
          await new Promise(ok => setTimeout(ok, 1000));
        }
      } catch (e) {
        status.textContent = "disconnected";
        await new Promise(ok => setTimeout(ok, 1000));
      }
    }
  }

  async function flush() {
    if (sending || pending.length === 0) return;
    sending = true;
    const batch = pending;
    pending = [];
    try {
      await fetch(q("/events"), { method: "POST", body: JSON.stringify(batch),
                                  headers: { "Content-Type": "application/json" } });
    } finally {
      sending = false;
      if (pending.length) flush();
    }
  }

  function send(event) {
    if (frameWidth === 0) return;  // no frame yet: nothing to point at
    // Only the latest of consecutive moves matters.
    const last = pending[pending.length - 1];
    if (event.type === "move" && last && last.type === "move") pending[pending.length - 1] = event;
    else pending.push(event);
    flush();
  }

  function at(e) {
    const box = img.getBoundingClientRect();
    return { x: (e.clientX - box.left) * frameWidth / box.width,
             y: (e.clientY - box.top) * frameHeight / box.height };
  }

  img.addEventListener("pointermove", e => send({ type: "move", ...at(e) }));
  img.addEventListener("pointerdown", e => {
    img.setPointerCapture(e.pointerId);
    img.focus();
    send({ type: "down", button: e.button, ...at(e) });
    e.preventDefault();
  });
  img.addEventListener("pointerup", e => send({ type: "up", button: e.button, ...at(e) }));
  img.addEventListener("contextmenu", e => e.preventDefault());
  img.addEventListener("wheel", e => {
    send({ type: "wheel", dx: -Math.sign(e.deltaX), dy: -Math.sign(e.deltaY), ...at(e) });
    e.preventDefault();
  }, { passive: false });
  const key = (e, down) => {
    send({ type: "key", key: e.key, down, ctrl: e.ctrlKey, shift: e.shiftKey, alt: e.altKey });
    if (down && e.key.length === 1 && !e.ctrlKey && !e.altKey) send({ type: "text", text: e.key });
    e.preventDefault();
  };
  img.addEventListener("keydown", e => key(e, true));
  img.addEventListener("keyup", e => key(e, false));

  poll();
})();
