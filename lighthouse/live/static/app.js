// Each server-sent event is {version, error, line, clock}: reload the image (a new URL per version,
// so the page itself never reloads), show the error over the last good image, show the timing line.
// An animated scene's clock ({time, frame, fps, duration, playing}) shows the controls: play and
// pause, and a slider to scrub, each posted to /control (the watcher renders the frame due).
const img = document.getElementById("render");
const overlay = document.getElementById("error");
const line = document.getElementById("line");
const controls = document.getElementById("controls");
const play = document.getElementById("play");
const scrub = document.getElementById("scrub");
const shownTime = document.getElementById("time");
let shown = -1;
let playing = false;
let dragging = false;

function control(body) {
  fetch("/control", {method: "POST", headers: {"Content-Type": "application/json"}, body: JSON.stringify(body)});
}

play.onclick = () => control({play: !playing});
scrub.oninput = () => { dragging = true; control({seek: Number(scrub.value)}); };
scrub.onchange = () => { dragging = false; };

function showClock(clock) {
  controls.hidden = clock === null;
  if (clock === null) return;
  playing = clock.playing;
  play.textContent = playing ? "pause" : "play";
  scrub.max = String(clock.duration ?? Math.max(clock.time, 1));
  scrub.step = String(1 / clock.fps);
  if (!dragging) scrub.value = String(clock.time);
  shownTime.textContent = `${clock.time.toFixed(2)} s, frame ${clock.frame}`;
  controls.dataset.time = String(clock.time);
}

const events = new EventSource("/events");
events.onmessage = (event) => {
  const state = JSON.parse(event.data);
  line.textContent = state.line;
  showClock(state.clock);
  if (state.error) {
    overlay.textContent = state.error;
    overlay.classList.add("shown");
  } else {
    overlay.classList.remove("shown");
    if (state.version !== shown) {
      img.src = "/image.png?v=" + state.version;
      img.dataset.version = String(state.version);
      shown = state.version;
    }
  }
};
