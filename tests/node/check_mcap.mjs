// An independent check of a helix MCAP recording with the reference readers (@mcap/core, the
// MCAP project's TypeScript implementation; @foxglove/omgidl-parser and -serialization, the
// decoders Foxglove uses), none of them written here.
//
//   node check_mcap.mjs FILE [--killed] [--dump TOPIC]
//
// Reads every record in order (CRCs checked); unless --killed (a file left by a kill: no
// summary), also opens it as an indexed reader and checks the summary against the records: the
// statistics, one chunk index per chunk, every channel's schema (omgidl, named by its type),
// and readMessages() through the message indexes giving every message once, in log-time order.
// Every message is decoded with its channel's schema; its schema_version must be the channel's.
// A channel with one of Foxglove's schemas (foxglove::Type) must have Foxglove's fields, in
// order, with their types (@foxglove/schemas, the definitions Foxglove generates its own from).
// Prints a JSON summary {complete, records, chunks, channels: {topic: {type, count, decoded}}};
// --dump TOPIC prints that topic's decoded messages instead. Exit status 1 on any mismatch.
import { readFileSync } from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import foxglove from "@foxglove/schemas/internal.js";

const args = process.argv.slice(2);
const file = args[0];
const killed = args.includes("--killed");
const dumpAt = args.indexOf("--dump");
const dumpTopic = dumpAt >= 0 ? args[dumpAt + 1] : undefined;
const errors = [];
const fail = (what) => errors.push(what);

const bytes = new Uint8Array(readFileSync(file));
const stream = new McapStreamReader({ validateCrcs: true, includeChunks: true });
stream.append(bytes);
const schemas = new Map();
const channels = new Map();
const counts = new Map();
let records = 0;
let chunks = 0;
let streamError;
try {
  for (let r; (r = stream.nextRecord()); ) {
    ++records;
    if (r.type === "Schema") schemas.set(r.id, r);
    if (r.type === "Channel") channels.set(r.id, r);
    if (r.type === "Message") counts.set(r.channelId, (counts.get(r.channelId) ?? 0) + 1);
    if (r.type === "Chunk") ++chunks;
  }
} catch (e) {
  streamError = String(e);
}
const complete = stream.done();
if (!killed && streamError) fail(`stream reader: ${streamError}`);
if (!killed && !complete) fail(`stream reader: ${stream.bytesRemaining()} bytes left unparsed`);

// `typeName` of the parsed IDL `defs` against Foxglove's definition `schema`.
function sameShape(defs, typeName, schema, path) {
  const def = defs.find((d) => d.name === typeName);
  if (!def) return fail(`${path}: no definition ${typeName}`);
  const fields = def.definitions.filter((f) => !f.isConstant);
  if (fields.length !== schema.fields.length) {
    fail(`${path}: ${fields.length} fields, Foxglove's ${schema.name} has ${schema.fields.length}`);
  }
  schema.fields.forEach((f, i) => {
    const mine = fields[i];
    const at = `${path}.${f.name}`;
    if (!mine || mine.name !== f.name) return fail(`${at}: field ${i} is ${mine?.name}`);
    if (Boolean(f.array) !== Boolean(mine.isArray)) fail(`${at}: array ${mine.isArray}`);
    if (f.type.type === "primitive") {
      if (mine.type !== f.type.name) fail(`${at}: ${mine.type}, Foxglove's is ${f.type.name}`);
    } else {
      sameShape(defs, mine.type, f.type.schema, at);
    }
  });
}

const readers = new Map();
function readerOf(channel) {
  if (!readers.has(channel.id)) {
    const schema = schemas.get(channel.schemaId);
    if (!schema) {
      fail(`${channel.topic}: no schema ${channel.schemaId}`);
      readers.set(channel.id, undefined);
    } else {
      if (schema.encoding !== "omgidl") fail(`${channel.topic}: schema encoding ${schema.encoding}`);
      if (channel.messageEncoding !== "cdr") fail(`${channel.topic}: encoding ${channel.messageEncoding}`);
      const text = new TextDecoder().decode(schema.data);
      const defs = parseIDL(text);
      if (schema.name.startsWith("foxglove::")) {
        const theirs = foxglove.foxgloveMessageSchemas[schema.name.slice("foxglove::".length)];
        if (!theirs) fail(`${channel.topic}: ${schema.name} is not one of Foxglove's schemas`);
        else sameShape(defs, schema.name, theirs, schema.name);
      }
      readers.set(channel.id, new MessageReader(schema.name, defs));
    }
  }
  return readers.get(channel.id);
}

const summary = { complete, records, chunks, channels: {} };
for (const [id, ch] of channels) {
  summary.channels[ch.topic] = {
    type: schemas.get(ch.schemaId)?.name,
    count: counts.get(id) ?? 0,
    decoded: 0,
  };
}
const dumped = [];
const json = (_k, v) => (typeof v === "bigint" ? v.toString() : v);
function decode(channel, data) {
  const reader = readerOf(channel);
  if (!reader) return;
  const m = reader.readMessage(data);
  const version = Number(channel.metadata.get("schema_version") ?? 0);
  if (version !== 0 && m.schema_version !== version) {
    fail(`${channel.topic}: schema_version ${m.schema_version}, channel says ${version}`);
  }
  ++summary.channels[channel.topic].decoded;
  if (channel.topic === dumpTopic) dumped.push(m);
}

if (killed) {
  // What a kill leaves: the messages of every complete chunk, decoded in file order.
  const again = new McapStreamReader({ validateCrcs: true });
  again.append(bytes);
  try {
    for (let r; (r = again.nextRecord()); ) {
      if (r.type === "Message") decode(channels.get(r.channelId), r.data);
    }
  } catch (e) {
    summary.streamError = String(e);
  }
} else {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  let indexed;
  try {
    indexed = await McapIndexedReader.Initialize({ readable });
  } catch (e) {
    console.error(`check_mcap: ${file}: indexed reader: ${e}`);
    process.exit(1);
  }
  const stats = indexed.statistics;
  if (!stats) fail("no statistics in the summary");
  let total = 0;
  for (const n of counts.values()) total += n;
  if (stats && stats.messageCount !== BigInt(total)) {
    fail(`statistics: ${stats.messageCount} messages, the file has ${total}`);
  }
  if (stats && stats.chunkCount !== chunks) fail(`statistics: ${stats.chunkCount} chunks, the file has ${chunks}`);
  if (indexed.chunkIndexes.length !== chunks) {
    fail(`${indexed.chunkIndexes.length} chunk indexes for ${chunks} chunks`);
  }
  for (const [id, ch] of channels) {
    const s = stats?.channelMessageCounts.get(id) ?? 0n;
    if (s !== BigInt(counts.get(id) ?? 0)) fail(`${ch.topic}: statistics say ${s} messages`);
    if (!indexed.channelsById.has(id)) fail(`${ch.topic}: not in the summary`);
  }
  const viaIndex = new Map();
  let last = 0n;
  for await (const m of indexed.readMessages()) {
    if (m.logTime < last) fail(`message at ${m.logTime} after ${last}: not in log-time order`);
    last = m.logTime;
    viaIndex.set(m.channelId, (viaIndex.get(m.channelId) ?? 0) + 1);
    decode(channels.get(m.channelId), m.data);
  }
  for (const [id, ch] of channels) {
    if ((viaIndex.get(id) ?? 0) !== (counts.get(id) ?? 0)) {
      fail(`${ch.topic}: ${viaIndex.get(id) ?? 0} messages through the indexes, ${counts.get(id) ?? 0} in the file`);
    }
  }
}
for (const [topic, c] of Object.entries(summary.channels)) {
  if (c.decoded !== c.count) fail(`${topic}: ${c.decoded} of ${c.count} messages decoded`);
}
if (errors.length > 0) {
  for (const e of errors) console.error(`check_mcap: ${file}: ${e}`);
}
console.log(JSON.stringify(dumpTopic ? dumped : summary, json, dumpTopic ? 0 : 1));
process.exit(errors.length > 0 ? 1 : 0);
