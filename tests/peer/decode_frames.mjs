// Decodes frames StripPilot encoded with node-mavlink and compares every field with what StripPilot
// says it sent: node decode_frames.mjs FRAMES.bin EXPECTED.json
//
// EXPECTED.json: {"frames": [{"name", "msgid", "seq", "sysid", "compid", "len", "fields"}],
// "crc_failures": N}, in the order of the frames in FRAMES.bin; the fields in the JSON form of
// mavlink_json.mjs. FRAMES.bin may also hold frames with a deliberately wrong checksum: exactly
// "crc_failures" of them must be rejected by node-mavlink's CRC check and none may be decoded.
// Each decoded frame must also come out byte for byte the same when node-mavlink encodes the
// decoded message again (same sequence number and ids), which checks StripPilot's payload
// truncation and checksum against node-mavlink's.
//
// Prints {"decoded", "crc_failures", "mismatches": [sentences]} on stdout; exits 1 on any mismatch.

import fs from 'node:fs';
import { Readable } from 'node:stream';

import { MavLinkProtocolV2, REGISTRY, fieldsToJson, parseStream } from './mavlink_json.mjs';

const [framesPath, expectedPath] = process.argv.slice(2);
if (!framesPath || !expectedPath) {
    process.stderr.write('usage: node decode_frames.mjs FRAMES.bin EXPECTED.json\n');
    process.exit(2);
}
const expected = JSON.parse(fs.readFileSync(expectedPath, 'utf8'));
const mismatches = [];
let decoded = 0;
let crcFailures = 0;

function same(a, b) {
    return JSON.stringify(a) === JSON.stringify(b);
}

function check(packet) {
    const i = decoded++;
    const want = expected.frames[i];
    const h = packet.header;
    if (!want) {
        mismatches.push(`frame ${i} (msgid ${h.msgid}) is more than the ${expected.frames.length} expected.`);
        return;
    }
    const where = `frame ${i} (${want.name})`;
    for (const [key, got] of [['msgid', h.msgid], ['seq', h.seq], ['sysid', h.sysid], ['compid', h.compid],
        ['len', h.payloadLength]]) {
        if (got !== want[key])
            mismatches.push(`${where}: header ${key} is ${got}, StripPilot sent ${want[key]}.`);
    }
    if (h.magic !== MavLinkProtocolV2.START_BYTE)
        mismatches.push(`${where}: not a MAVLink 2 frame (start byte ${h.magic}).`);
    const clazz = REGISTRY[h.msgid];
    if (!clazz) {
        mismatches.push(`${where}: node-mavlink does not know msgid ${h.msgid}.`);
        return;
    }
    if (clazz.MSG_NAME !== want.name)
        mismatches.push(`${where}: node-mavlink calls msgid ${h.msgid} ${clazz.MSG_NAME}.`);
    const data = packet.protocol.data(packet.payload, clazz);
    const got = fieldsToJson(clazz, data);
    for (const name of new Set([...Object.keys(got), ...Object.keys(want.fields)])) {
        if (!(name in want.fields))
            mismatches.push(`${where}: StripPilot gave no value for field ${name} (node-mavlink decoded ${JSON.stringify(got[name])}).`);
        else if (!(name in got))
            mismatches.push(`${where}: node-mavlink has no field ${name}.`);
        else if (!same(got[name], want.fields[name]))
            mismatches.push(`${where}: field ${name} decodes as ${JSON.stringify(got[name])}, StripPilot sent ${JSON.stringify(want.fields[name])}.`);
    }
    const again = new MavLinkProtocolV2(h.sysid, h.compid).serialize(data, h.seq);
    if (!again.equals(packet.buffer))
        mismatches.push(`${where}: node-mavlink encodes it as ${again.toString('hex')}, StripPilot sent ${packet.buffer.toString('hex')}.`);
}

const input = Readable.from([fs.readFileSync(framesPath)]);
const { splitter, parser } = parseStream(input, check, () => { crcFailures++; });
parser.on('end', () => {
    if (decoded !== expected.frames.length)
        mismatches.push(`node-mavlink decoded ${decoded} frames, StripPilot sent ${expected.frames.length} good ones.`);
    if (crcFailures !== expected.crc_failures)
        mismatches.push(`node-mavlink rejected ${crcFailures} frames for their checksum, ${expected.crc_failures} were corrupted on purpose.`);
    if (splitter.unknownPackagesCount !== 0)
        mismatches.push(`node-mavlink skipped ${splitter.unknownPackagesCount} frames of messages it does not know.`);
    process.stdout.write(JSON.stringify({ decoded, crc_failures: crcFailures, mismatches }, null, 1) + '\n');
    process.exit(mismatches.length === 0 ? 0 : 1);
});
