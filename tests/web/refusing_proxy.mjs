// The browsers' proxy for every host but loopback (which browsers never proxy): it accepts a
// connection, writes down what it asked for ("CONNECT host:443", "GET http://host/..."), and
// closes it. So nothing the browser does, page or browser internals, reaches past this machine,
// and whatever tried is listed for the test to fail on.
import net from "node:net";

export async function startRefusingProxy() {
  const attempts = [];
  const server = net.createServer((socket) => {
    let head = "";
    socket.on("data", (d) => {
      head += d.toString("latin1");
      if (!head.includes("\n")) return;
      attempts.push(head.split(/\r?\n/)[0]);
      socket.destroy();
    });
    socket.on("error", () => {});
    socket.setTimeout(2000, () => socket.destroy());
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  return { port: server.address().port, attempts, close: () => new Promise((r) => server.close(r)) };
}
