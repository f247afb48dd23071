// Encodes one or more frames of every message StripPilot speaks with node-mavlink, for StripPilot's
// parser to decode: node encode_frames.mjs OUT.bin OUT.json
//
// OUT.json: {"frames": [{"name", "msgid", "seq", "sysid", "compid", "len", "fields"}]}, fields in
// the JSON form of mavlink_json.mjs. The values are distinctive and mostly at the ends of their
// types' ranges. No payload here is all zeros: node-mavlink truncates such a payload to length 0,
// which serialization.md does not allow (the first byte is always sent).

import fs from 'node:fs';

import { BY_NAME, MavLinkProtocolV2, fieldsFromJson } from './mavlink_json.mjs';

const [binPath, jsonPath] = process.argv.slice(2);
if (!binPath || !jsonPath) {
    process.stderr.write('usage: node encode_frames.mjs OUT.bin OUT.json\n');
    process.exit(2);
}

const ftpAck = new Array(251).fill(0);
// seq 5, session 1, ACK for WriteFile, 4 data bytes, offset 256, data de ad be ef (ftp.md layout).
[5, 0, 1, 128, 4, 7, 0, 0, 0, 1, 0, 0, 0xde, 0xad, 0xbe, 0xef].forEach((b, i) => { ftpAck[i] = b; });
const ftpFull = Array.from({ length: 251 }, (_, i) => (i * 13 + 1) & 255);

const messages = [
    ['HEARTBEAT', { custom_mode: 4294967295, type: 10, autopilot: 12, base_mode: 157, system_status: 4, mavlink_version: 3 }],
    ['GLOBAL_POSITION_INT', { time_boot_ms: 123456789, lat: -2147483648, lon: 2147483647, alt: -1, relative_alt: 500,
        vx: 1, vy: -32768, vz: 32767, hdg: 65535 }],
    ['MISSION_CURRENT', { seq: 12, total: 65535, mission_state: 4, mission_mode: 2, mission_id: 1, fence_id: 2,
        rally_points_id: 4294967295 }],
    ['MISSION_CURRENT', { seq: 3, total: 0, mission_state: 0, mission_mode: 0, mission_id: 0, fence_id: 0, rally_points_id: 0 }],
    ['MISSION_REQUEST_LIST', { target_system: 255, target_component: 190, mission_type: 0 }],
    ['MISSION_COUNT', { count: 700, target_system: 255, target_component: 190, mission_type: 0, opaque_id: 2712847316 }],
    ['MISSION_CLEAR_ALL', { target_system: 255, target_component: 0, mission_type: 255 }],
    ['MISSION_ITEM_REACHED', { seq: 65535 }],
    // All zeros: node-mavlink sends length 0, which StripPilot's parser accepts (docs/robot-link.md).
    ['MISSION_ITEM_REACHED', { seq: 0 }],
    ['MISSION_ACK', { target_system: 255, target_component: 190, type: 13, mission_type: 2, opaque_id: 77 }],
    ['MISSION_REQUEST_INT', { seq: 699, target_system: 255, target_component: 190, mission_type: 0 }],
    ['MISSION_ITEM_INT', { param1: '0x3f800000', param2: '0xbf000000', param3: '0x80000000', param4: '0x7fc00000',
        x: -899999999, y: 1799999999, z: '0x42c80000', seq: 1, command: 16, target_system: 255,
        target_component: 190, frame: 6, current: 0, autocontinue: 1, mission_type: 0 }],
    ['MISSION_ITEM_INT', { param1: '0x3f800000', param2: '0x3f000000', param3: '0xbf800000', param4: '0x00000000',
        x: 0, y: 0, z: '0x00000000', seq: 65534, command: 178, target_system: 1, target_component: 1, frame: 2,
        current: 1, autocontinue: 0, mission_type: 1 }],
    ['COMMAND_LONG', { param1: '0x7f7fffff', param2: '0x00000001', param3: '0xc2f60000', param4: '0x3eaaaaab',
        param5: '0x00000000', param6: '0x7f800000', param7: '0xff800000', command: 300, target_system: 1,
        target_component: 1, confirmation: 0 }],
    ['COMMAND_ACK', { command: 300, result: 4, progress: 255, result_param2: -2147483648, target_system: 255,
        target_component: 190 }],
    ['COMMAND_ACK', { command: 65535, result: 0, progress: 0, result_param2: 0, target_system: 0, target_component: 0 }],
    ['FILE_TRANSFER_PROTOCOL', { target_network: 0, target_system: 255, target_component: 190, payload: ftpAck }],
    ['FILE_TRANSFER_PROTOCOL', { target_network: 3, target_system: 1, target_component: 1, payload: ftpFull }],
    ['STATUSTEXT', { severity: 2, text: 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwx', id: 513, chunk_seq: 1 }],
    ['STATUSTEXT', { severity: 6, text: 'Mission accepted at 21.5 \u00b0C', id: 0, chunk_seq: 0 }],
];

const chunks = [];
const frames = [];
let seq = 250;  // wraps past 255 on the way
messages.forEach(([name, fields], i) => {
    const clazz = BY_NAME[name];
    const [sysid, compid] = i % 5 === 4 ? [1, 1] : [7, 42];
    const buffer = new MavLinkProtocolV2(sysid, compid).serialize(fieldsFromJson(clazz, fields), seq);
    frames.push({ name, msgid: clazz.MSG_ID, seq, sysid, compid, len: buffer[1], fields });
    chunks.push(buffer);
    seq = (seq + 1) & 255;
});
fs.writeFileSync(binPath, Buffer.concat(chunks));
fs.writeFileSync(jsonPath, JSON.stringify({ frames }, null, 1));
