// Reads an MCAP file written by terrlab::mcap::Writer with the official @mcap/core readers and prints the
// message count per channel. Usage: node mcap_js_check.mjs FILE.mcap [EXPECTED e.g. "/a=300,/b=200" [OUT.mcap]]
// With OUT.mcap it also writes a file with @mcap/core's McapWriter (for the reverse check by our Reader).
// Exit 0 when readable (and counts match EXPECTED if given), 1 otherwise.
import { open, readFile, writeFile } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader, McapWriter, TempBuffer } from "@mcap/core";

const [file, expected, out] = process.argv.slice(2);
if (!file) {
  console.error("usage: node mcap_js_check.mjs FILE.mcap [topic=count,...]");
  process.exit(2);
}

const handle = await open(file, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, length) => {
    const buf = new Uint8Array(Number(length));
    const { bytesRead } = await handle.read(buf, 0, buf.length, Number(offset));
    if (bytesRead !== buf.length) throw new Error(`short read at ${offset}`);
    return buf;
  },
};

let failed = false;
const fail = (msg) => {
  console.error(`FAIL: ${msg}`);
  failed = true;
};

// 1. Indexed reader: footer, summary (CRC checked), chunk indexes, message indexes, chunk CRCs.
const reader = await McapIndexedReader.Initialize({ readable });
const topicOf = new Map([...reader.channelsById].map(([id, ch]) => [id, ch.topic]));
const indexed = new Map();
let lastTime = -1n;
for await (const msg of reader.readMessages()) {
  if (msg.logTime < lastTime) fail(`log time went backwards at channel ${msg.channelId}`);
  lastTime = msg.logTime;
  const topic = topicOf.get(msg.channelId);
  indexed.set(topic, (indexed.get(topic) ?? 0) + 1);
}
console.log(`@mcap/core indexed reader: header library="${reader.header.library}"`);
for (const [id, schema] of reader.schemasById) console.log(`  schema ${id}: ${schema.name} (${schema.encoding})`);
for (const [id, ch] of reader.channelsById) {
  const stat = reader.statistics?.channelMessageCounts.get(id);
  console.log(`  channel ${id}: ${ch.topic} [${ch.messageEncoding}] messages=${indexed.get(ch.topic) ?? 0} statistics=${stat}`);
  if (stat !== undefined && BigInt(indexed.get(ch.topic) ?? 0) !== stat) fail(`statistics disagree for ${ch.topic}`);
}
await handle.close();

// 2. Stream reader over the whole file: record framing from magic to magic, chunk CRCs.
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(await readFile(file));
const streamed = new Map();
const streamTopics = new Map();
let sawFooter = false;
for (let rec; (rec = stream.nextRecord()); ) {
  if (rec.type === "Channel") streamTopics.set(rec.id, rec.topic);
  if (rec.type === "Message") {
    const topic = streamTopics.get(rec.channelId);
    streamed.set(topic, (streamed.get(topic) ?? 0) + 1);
  }
  if (rec.type === "Footer") sawFooter = true;
}
if (!stream.done()) fail("stream reader did not reach the end of the file");
if (!sawFooter) fail("stream reader saw no Footer");
for (const [topic, n] of indexed) {
  if (streamed.get(topic) !== n) fail(`stream reader count ${streamed.get(topic)} != indexed ${n} for ${topic}`);
}
console.log(`@mcap/core stream reader: ${[...streamed].map(([t, n]) => `${t}=${n}`).join(", ")}`);

if (expected) {
  for (const pair of expected.split(",")) {
    const [topic, n] = pair.split("=");
    if ((indexed.get(topic) ?? 0) !== Number(n)) fail(`${topic}: expected ${n}, read ${indexed.get(topic) ?? 0}`);
  }
}
if (out) {
  // /x=70, /y=30 with small uncompressed chunks and interleaved, partly out-of-order times.
  const buffer = new TempBuffer();
  const writer = new McapWriter({ writable: buffer, chunkSize: 512 });
  await writer.start({ profile: "", library: "@mcap/core check" });
  const schemaId = await writer.registerSchema({
    name: "terrlab::Pose",
    encoding: "omgidl",
    data: new TextEncoder().encode("module terrlab { struct Pose { double x; }; };"),
  });
  const x = await writer.registerChannel({ topic: "/x", messageEncoding: "cdr", schemaId, metadata: new Map([["k", "v"]]) });
  const y = await writer.registerChannel({ topic: "/y", messageEncoding: "cdr", schemaId, metadata: new Map() });
  for (let i = 0; i < 100; i++) {
    const t = BigInt(i % 10 === 9 ? i * 1000 - 5000 : i * 1000);
    await writer.addMessage({ channelId: i % 10 < 3 ? y : x, sequence: i, logTime: t, publishTime: t, data: new Uint8Array(i % 17) });
  }
  await writer.end();
  await writeFile(out, buffer.get());
  console.log(`wrote ${out} with @mcap/core McapWriter: /x=70, /y=30`);
}
process.exit(failed ? 1 : 0);
