// A client of itr's JSON-lines protocol in another language (Node.js, no packages).
// Usage: node examples/client.js PORT SCENE.json
// It starts a dialogue on the scene and answers as a person who wants the first purple
// square would; it prints each prompt and the result.
const net = require("net");
const fs = require("fs");

const [port, scenePath] = process.argv.slice(2);
const scene = JSON.parse(fs.readFileSync(scenePath, "utf8"));
const answers = { shape: "square", color: "purple", location: "yes", confirm: "yes" };
const socket = net.createConnection({ host: "127.0.0.1", port: Number(port) });
let buffer = "";
let nextId = 1;

function send(request) {
  socket.write(JSON.stringify({ id: nextId++, ...request }) + "\n");
}

// the thesis flow, whose questions (shape, colour, halves) this fixed list of answers fits
socket.on("connect", () => send({ op: "start", scene, flow: "thesis" }));
socket.on("data", (chunk) => {
  buffer += chunk.toString("utf8");
  let newline;
  while ((newline = buffer.indexOf("\n")) >= 0) {
    const reply = JSON.parse(buffer.slice(0, newline));
    buffer = buffer.slice(newline + 1);
    if (reply.error) {
      console.error(`error ${reply.error.code}: ${reply.error.message}`);
      process.exit(1);
    }
    console.log(`robot: ${reply.prompt.text}`);
    if (reply.finished) {
      console.log(`${reply.result.outcome} after ${reply.result.questions} questions`);
      socket.end();
      return;
    }
    const text = answers[reply.prompt.kind] || "quit";
    console.log(`person: ${text}`);
    send({ op: "answer", session: reply.session, text });
  }
});
socket.on("error", (err) => {
  console.error(String(err));
  process.exit(1);
});
