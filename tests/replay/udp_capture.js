#!/usr/bin/env node
// udp_capture.js - every datagram to 127.0.0.1:PORT, as it came: one line
// of hex per datagram, in arrival order, so that two runs' PDUs compare
// byte for byte with cmp.  No decoding (open-dis decodes them in
// tests/dis/); prints "listening" on stderr once bound, the count at the end.
//
//   node udp_capture.js PORT TIMEOUT_MS > pdus.hex
//
// Ends on SIGTERM (exit 0) or after TIMEOUT_MS (exit 1).
'use strict';

const dgram = require('dgram');

const port = Number(process.argv[2]);
const timeoutMs = Number(process.argv[3]);
if (!(port > 0 && port < 65536) || !(timeoutMs > 0)) {
  process.stderr.write('usage: node udp_capture.js PORT TIMEOUT_MS\n');
  process.exit(2);
}
const lines = [];
const socket = dgram.createSocket('udp4');
socket.on('message', (msg) => lines.push(msg.toString('hex')));
const finish = (code) => {
  process.stdout.write(lines.map((l) => l + '\n').join(''), () => {
    process.stderr.write(`udp_capture: ${lines.length} datagrams\n`);
    process.exit(code);
  });
};
process.on('SIGTERM', () => finish(0));
setTimeout(() => finish(1), timeoutMs);
socket.bind(port, '127.0.0.1', () => process.stderr.write('listening\n'));
