// Each server-sent event is {version, error, line}: reload the image (a new URL per version, so
// the page itself never reloads), show the error over the last good image, show the timing line.
const img = document.getElementById("render");
const overlay = document.getElementById("error");
const line = document.getElementById("line");
let shown = -1;

const events = new EventSource("/events");
events.onmessage = (event) => {
  const state = JSON.parse(event.data);
  line.textContent = state.line;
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
