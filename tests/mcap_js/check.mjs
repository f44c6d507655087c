// Decodes an MCAP file written by agrimap with independent readers -- @mcap/core (indexed
// reader through the summary and message indexes, and the streaming reader with CRC checks),
// @foxglove/rosmsg (ros2msg schemas) and @foxglove/rosmsg2-serialization (CDR) -- and compares
// every message with the values the fixture wrote (expected.json).
// Usage: node check.mjs FIXTURE_BINARY WORK_DIR
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync } from "node:fs";
import { open } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress } from "fzstd";

const [fixture, dir] = process.argv.slice(2);
let failures = 0;
function check(ok, what) {
  if (!ok) {
    failures++;
    if (failures <= 20) console.error("FAIL: " + what);
  }
}
const near = (a, b, tol = 1e-9) => Math.abs(a - b) <= tol;
const f32 = (v) => Math.fround(v);
function sameNumber(got, want) {
  if (want === "nan") return Number.isNaN(got);
  if (want === "inf") return got === Infinity;
  if (want === "-inf") return got === -Infinity;
  return got === f32(want);
}
function sameStamp(got, want) {
  return got.sec === want.sec && got.nanosec === want.nanosec;
}

mkdirSync(dir, { recursive: true });
execFileSync(fixture, [dir], { stdio: "inherit" });
const path = `${dir}/agrimap.mcap`;
const expected = JSON.parse(readFileSync(`${dir}/expected.json`, "utf8"));
const decompressHandlers = { zstd: (buffer) => decompress(buffer) };

// 1. The indexed reader: summary, chunk indexes, message indexes.
const handle = await open(path, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, size) => {
    const buf = new Uint8Array(Number(size));
    await handle.read(buf, 0, Number(size), Number(offset));
    return buf;
  },
};
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
check(reader.header.profile === "ros2", `profile ${reader.header.profile}`);
check(reader.chunkIndexes.length > 1, `chunk indexes: ${reader.chunkIndexes.length}`);
for (const ci of reader.chunkIndexes) {
  check(ci.compression === expected.compression, `chunk compression ${ci.compression}`);
}
const topics = new Map(); // channel id -> {topic, type, reader, messages}
for (const [id, ch] of reader.channelsById) {
  const schema = reader.schemasById.get(ch.schemaId);
  check(schema?.encoding === "ros2msg", `schema encoding of ${ch.topic}: ${schema?.encoding}`);
  check(ch.messageEncoding === "cdr", `message encoding of ${ch.topic}`);
  const text = new TextDecoder().decode(schema.data);
  topics.set(id, {
    topic: ch.topic,
    type: schema.name,
    reader: new MessageReader(parse(text, { ros2: true })),
    messages: [],
  });
}
const stats = reader.statistics;
let total = 0;
for (const [topic, want] of Object.entries(expected.topics)) {
  const t = [...topics.values()].find((x) => x.topic === topic);
  check(t !== undefined, `topic ${topic} missing`);
  if (!t) continue;
  check(t.type === want.type, `${topic} type ${t.type}`);
  const id = [...topics.entries()].find(([, x]) => x === t)[0];
  check(Number(stats.channelMessageCounts.get(id)) === want.count, `${topic} statistics count`);
  total += want.count;
}
check(Number(stats.messageCount) === total, `statistics message count ${stats.messageCount}`);
let lastTime = -1n;
for await (const m of reader.readMessages()) {
  const t = topics.get(m.channelId);
  check(m.logTime >= lastTime, "messages in log-time order");
  lastTime = m.logTime;
  const msg = t.reader.readMessage(m.data);
  t.messages.push({ logTime: m.logTime, msg });
}
const byTopic = (name) => [...topics.values()].find((x) => x.topic === name).messages;
for (const [topic, want] of Object.entries(expected.topics)) {
  check(byTopic(topic).length === want.count, `${topic}: ${byTopic(topic).length} messages`);
}

// 2. The field values, message by message.
byTopic("/scan").forEach(({ logTime, msg }, i) => {
  const w = expected.scans[i];
  check(sameStamp(msg.header.stamp, w.stamp), `scan ${i} stamp`);
  check(logTime === BigInt(w.stamp.sec) * 1000000000n + BigInt(w.stamp.nanosec), `scan ${i} log time`);
  check(msg.header.frame_id === w.frame_id, `scan ${i} frame_id`);
  check(msg.angle_min === f32(w.angle_min), `scan ${i} angle_min`);
  check(msg.angle_increment === f32(w.angle_increment), `scan ${i} angle_increment`);
  check(msg.range_max === f32(w.range_max), `scan ${i} range_max`);
  check(msg.ranges.length === w.ranges.length, `scan ${i} range count`);
  w.ranges.forEach((r, k) => check(sameNumber(msg.ranges[k], r), `scan ${i} range ${k}`));
});
byTopic("/wheel/odom").forEach(({ msg }, i) => {
  const w = expected.odometry[i];
  check(sameStamp(msg.header.stamp, w.stamp), `odom ${i} stamp`);
  check(msg.header.frame_id === w.frame_id && msg.child_frame_id === w.child_frame_id, `odom ${i} frames`);
  const p = msg.pose.pose.position;
  const q = msg.pose.pose.orientation;
  check(near(p.x, w.position[0]) && near(p.y, w.position[1]) && near(p.z, w.position[2]), `odom ${i} position`);
  check(near(q.x, w.orientation[0]) && near(q.z, w.orientation[2]) && near(q.w, w.orientation[3]), `odom ${i} orientation`);
  check(msg.pose.covariance.length === 36 && near(msg.pose.covariance[0], w.covariance0), `odom ${i} covariance`);
  check(near(msg.twist.twist.linear.x, w.linear_x), `odom ${i} twist`);
});
byTopic("/velodyne_points").forEach(({ msg }, i) => {
  const w = expected.clouds[i];
  check(sameStamp(msg.header.stamp, w.stamp), `cloud ${i} stamp`);
  check(msg.header.frame_id === w.frame_id, `cloud ${i} frame_id`);
  check(msg.width * msg.height === w.width, `cloud ${i} points ${msg.width}x${msg.height}`);
  check(msg.data.length === msg.row_step * msg.height, `cloud ${i} data size`);
  const field = Object.fromEntries(msg.fields.map((f) => [f.name, f]));
  for (const name of ["x", "y", "z", "intensity", "ring"]) check(name in field, `cloud field ${name}`);
  const view = new DataView(msg.data.buffer, msg.data.byteOffset, msg.data.byteLength);
  const get = (f, base) =>
    f.datatype === 7 ? view.getFloat32(base + f.offset, true)
      : f.datatype === 4 ? view.getUint16(base + f.offset, true)
        : NaN;
  w.first_points.forEach((pt, k) => {
    const base = k * msg.point_step;
    ["x", "y", "z", "intensity", "ring"].forEach((name, j) =>
      check(get(field[name], base) === f32(pt[j]), `cloud ${i} point ${k} ${name}`));
  });
});
const checkTf = (got, w, what) => {
  check(sameStamp(got.header.stamp, w.stamp), `${what} stamp`);
  check(got.header.frame_id === w.parent && got.child_frame_id === w.child, `${what} frames`);
  const tr = got.transform.translation;
  const r = got.transform.rotation;
  check(near(tr.x, w.translation[0]) && near(tr.y, w.translation[1]) && near(tr.z, w.translation[2]), `${what} translation`);
  check(near(r.x, w.rotation[0]) && near(r.y, w.rotation[1]) && near(r.z, w.rotation[2]) && near(r.w, w.rotation[3]), `${what} rotation`);
};
byTopic("/tf").forEach(({ msg }, i) => {
  check(msg.transforms.length === 1, `tf ${i} size`);
  checkTf(msg.transforms[0], expected.tf[i], `tf ${i}`);
});
const statics = byTopic("/tf_static")[0].msg.transforms;
check(statics.length === expected.tf_static.length, "tf_static size");
statics.forEach((t, i) => checkTf(t, expected.tf_static[i], `tf_static ${i}`));

// 3. The streaming reader over the whole file, validating every CRC (chunks, data, summary).
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(new Uint8Array(readFileSync(path)));
const kinds = {};
for (let r; (r = stream.nextRecord()) !== undefined;) kinds[r.type] = (kinds[r.type] ?? 0) + 1;
check(stream.done(), "stream reader reached the end magic");
check(kinds.Message === total, `stream messages ${kinds.Message}`);
check(kinds.Footer === 1 && kinds.DataEnd === 1, "footer and data end");
check(kinds.ChunkIndex === reader.chunkIndexes.length, "chunk index records");
check((kinds.SummaryOffset ?? 0) >= 4, "summary offsets");
await handle.close();

if (failures) {
  console.error(`${failures} check(s) failed`);
  process.exit(1);
}
console.log(`ok: ${total} messages on ${topics.size} topics decoded by @mcap/core + ` +
  `@foxglove/rosmsg2-serialization match what agrimap wrote (records: ${JSON.stringify(kinds)})`);
