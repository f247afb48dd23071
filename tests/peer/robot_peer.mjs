// An independent MAVLink 2 rover for StripPilot's tests, written with node-mavlink only: its
// splitter checks every frame's CRC with node-mavlink's own CRC_EXTRA table, its parser and
// message classes decode the fields, and MavLinkProtocolV2 encodes the answers. Nothing here
// comes from StripPilot's core/link.
//
// Bytes arrive on stdin and leave on stdout: socat joins them to a pty
//   socat pty,raw,echo=0,link=DEVICE EXEC:'node robot_peer.mjs'
// so StripPilot talks to it over a real serial device. It sends HEARTBEAT at 1 Hz and serves the
// MAVLink mission protocol (mavlink.io/en/services/mission.html): MISSION_COUNT, then a
// MISSION_REQUEST_INT per item, then MISSION_ACK; MISSION_REQUEST_LIST answered with MISSION_COUNT
// and each MISSION_REQUEST_INT with the stored MISSION_ITEM_INT; MISSION_CLEAR_ALL; and
// COMMAND_LONG MAV_CMD_MISSION_START with a COMMAND_ACK.
//
// Environment: STRIPPILOT_PEER_REPORT (required) is where the JSON report goes when the input
// ends or on SIGTERM/SIGINT; "<report>.ready" is created once the peer listens.
// STRIPPILOT_PEER_SYSID / STRIPPILOT_PEER_COMPID are its ids (default 1 and 1, what StripPilot
// addresses by default).

import fs from 'node:fs';

import mavlink from 'node-mavlink';

import { MavLinkProtocolV2, REGISTRY, fieldsToJson, parseStream } from './mavlink_json.mjs';

const { minimal, common } = mavlink;

const reportPath = process.env.STRIPPILOT_PEER_REPORT;
if (!reportPath) {
    process.stderr.write('robot_peer: set STRIPPILOT_PEER_REPORT to the file the report is written to.\n');
    process.exit(2);
}
const sysid = Number(process.env.STRIPPILOT_PEER_SYSID ?? 1);
const compid = Number(process.env.STRIPPILOT_PEER_COMPID ?? 1);
const protocol = new MavLinkProtocolV2(sysid, compid);

const report = {
    frames: {},            // frames received per message name
    crc_failures: 0,       // frames node-mavlink's splitter rejected for their checksum
    unknown_messages: 0,   // frames with a msgid node-mavlink does not know
    not_v2: 0,             // MAVLink 1 frames (StripPilot must only send MAVLink 2)
    signed: 0,             // frames with the signing flag (StripPilot does not sign)
    seq_gaps: 0,           // frames missing between consecutive sequence numbers of one sender
    senders: [],           // "sysid/compid" of everyone who sent us something
    not_addressed: 0,      // mission messages with other target ids than ours
    duplicate_items: 0,    // MISSION_ITEM_INT for an item we already had (the sender resent it)
    protocol_errors: [],   // anything out of the mission protocol's order, as sentences
    acks_sent: [],         // MAV_MISSION_RESULT names of our MISSION_ACKs, in order
    acks_received: [],     // the same for the MISSION_ACKs StripPilot sent us
    read_backs: 0,         // MISSION_REQUEST_LIST answered
    mission_started: 0,    // MAV_CMD_MISSION_START accepted
    items: [],             // the stored mission, each item's fields by XML name
};

let outSeq = 0;
let closed = false;

function send(message) {
    if (closed)
        return;
    const buffer = protocol.serialize(message, outSeq);
    outSeq = (outSeq + 1) & 255;
    process.stdout.write(buffer);
}

function missionAck(to, result) {
    const ack = new common.MissionAck();
    ack.targetSystem = to.sysid;
    ack.targetComponent = to.compid;
    ack.type = result;
    ack.missionType = common.MavMissionType.MISSION;
    ack.opaqueId = 0;
    report.acks_sent.push(common.MavMissionResult[result]);
    send(ack);
}

function requestItem(to, seq) {
    const req = new common.MissionRequestInt();
    req.targetSystem = to.sysid;
    req.targetComponent = to.compid;
    req.seq = seq;
    req.missionType = common.MavMissionType.MISSION;
    send(req);
}

function heartbeat() {
    const hb = new minimal.Heartbeat();
    hb.type = minimal.MavType.GROUND_ROVER;
    hb.autopilot = minimal.MavAutopilot.GENERIC;
    hb.baseMode = minimal.MavModeFlag.CUSTOM_MODE_ENABLED;
    hb.customMode = 0;
    hb.systemStatus = minimal.MavState.STANDBY;
    hb.mavlinkVersion = 3;
    send(hb);
}

let stored = [];      // MissionItemInt instances, index = seq
let incoming = null;  // { from, count, items } while an upload runs
const lastSeq = new Map();

function addressedToUs(data) {
    if (data.targetSystem === sysid && (data.targetComponent === compid || data.targetComponent === 0))
        return true;
    report.not_addressed++;
    return false;
}

function onMissionCount(from, m) {
    if (m.missionType !== common.MavMissionType.MISSION) {
        missionAck(from, common.MavMissionResult.UNSUPPORTED);
        return;
    }
    if (m.count === 0) {
        stored = [];
        missionAck(from, common.MavMissionResult.ACCEPTED);
        return;
    }
    incoming = { from, count: m.count, items: [] };
    requestItem(from, 0);
}

function onMissionItem(from, m) {
    if (incoming === null) {
        report.protocol_errors.push(`MISSION_ITEM_INT ${m.seq} arrived with no upload running.`);
        return;
    }
    const next = incoming.items.length;
    if (m.seq < next) {
        report.duplicate_items++;
        requestItem(from, next);
        return;
    }
    if (m.seq > next) {
        report.protocol_errors.push(`MISSION_ITEM_INT ${m.seq} arrived when item ${next} was requested.`);
        requestItem(from, next);
        return;
    }
    incoming.items.push(m);
    if (incoming.items.length < incoming.count) {
        requestItem(from, incoming.items.length);
        return;
    }
    stored = incoming.items;
    incoming = null;
    missionAck(from, common.MavMissionResult.ACCEPTED);
}

function onRequestList(from, m) {
    if (m.missionType !== common.MavMissionType.MISSION) {
        missionAck(from, common.MavMissionResult.UNSUPPORTED);
        return;
    }
    report.read_backs++;
    const count = new common.MissionCount();
    count.targetSystem = from.sysid;
    count.targetComponent = from.compid;
    count.count = stored.length;
    count.missionType = common.MavMissionType.MISSION;
    count.opaqueId = 0;
    send(count);
}

function onRequestInt(from, m) {
    if (m.seq >= stored.length) {
        report.protocol_errors.push(`MISSION_REQUEST_INT for item ${m.seq} of a ${stored.length}-item mission.`);
        missionAck(from, common.MavMissionResult.INVALID_SEQUENCE);
        return;
    }
    const item = new common.MissionItemInt();
    for (const field of common.MissionItemInt.FIELDS)
        item[field.name] = stored[m.seq][field.name];
    item.targetSystem = from.sysid;
    item.targetComponent = from.compid;
    send(item);
}

function onCommandLong(from, m) {
    const ack = new common.CommandAck();
    ack.command = m.command;
    ack.progress = 0;
    ack.resultParam2 = 0;
    ack.targetSystem = from.sysid;
    ack.targetComponent = from.compid;
    if (m.command === common.MavCmd.MISSION_START) {
        ack.result = stored.length > 0 ? common.MavResult.ACCEPTED : common.MavResult.DENIED;
        if (stored.length > 0)
            report.mission_started++;
    } else {
        ack.result = common.MavResult.UNSUPPORTED;
    }
    send(ack);
}

function onPacket(packet) {
    const h = packet.header;
    if (h.magic !== MavLinkProtocolV2.START_BYTE) {
        report.not_v2++;
        return;
    }
    if (h.incompatibilityFlags & MavLinkProtocolV2.IFLAG_SIGNED)
        report.signed++;
    const from = { sysid: h.sysid, compid: h.compid };
    const key = `${h.sysid}/${h.compid}`;
    if (!report.senders.includes(key))
        report.senders.push(key);
    if (lastSeq.has(key))
        report.seq_gaps += (h.seq - lastSeq.get(key) - 1) & 255;
    lastSeq.set(key, h.seq);

    const clazz = REGISTRY[h.msgid];
    if (!clazz) {
        report.unknown_messages++;
        return;
    }
    report.frames[clazz.MSG_NAME] = (report.frames[clazz.MSG_NAME] ?? 0) + 1;
    const m = packet.protocol.data(packet.payload, clazz);
    switch (clazz) {
    case common.MissionCount:
        if (addressedToUs(m))
            onMissionCount(from, m);
        break;
    case common.MissionItemInt:
        if (addressedToUs(m))
            onMissionItem(from, m);
        break;
    case common.MissionRequestList:
        if (addressedToUs(m))
            onRequestList(from, m);
        break;
    case common.MissionRequestInt:
        if (addressedToUs(m))
            onRequestInt(from, m);
        break;
    case common.MissionAck:
        if (addressedToUs(m))
            report.acks_received.push(common.MavMissionResult[m.type] ?? `MAV_MISSION_RESULT ${m.type}`);
        break;
    case common.MissionClearAll:
        if (addressedToUs(m)) {
            stored = [];
            incoming = null;
            missionAck(from, common.MavMissionResult.ACCEPTED);
        }
        break;
    case common.CommandLong:
        if (addressedToUs(m))
            onCommandLong(from, m);
        break;
    default:
        break;
    }
}

const { splitter, parser } = parseStream(process.stdin, onPacket, () => { report.crc_failures++; });

const timer = setInterval(heartbeat, 1000);
heartbeat();

function finish() {
    if (closed)
        return;
    closed = true;
    clearInterval(timer);
    // The splitter's own counts, beside ours: a CRC failure must show in both.
    report.splitter = {
        valid: splitter.validPackages,
        invalid: splitter.invalidPackages,
        unknown: splitter.unknownPackagesCount,
    };
    report.items = stored.map((item) => fieldsToJson(common.MissionItemInt, item));
    if (incoming !== null)
        report.protocol_errors.push(`An upload was left unfinished after ${incoming.items.length} of ${incoming.count} items.`);
    const tmp = `${reportPath}.tmp`;
    fs.writeFileSync(tmp, JSON.stringify(report, null, 1));
    fs.renameSync(tmp, reportPath);
    process.exit(0);
}

// The parser ends after the splitter has handed it the last frame of the input.
parser.on('end', finish);
process.stdin.on('error', finish);
// socat gone: writes fail with EPIPE; the report still goes out.
process.stdout.on('error', finish);
process.on('SIGTERM', finish);
process.on('SIGINT', finish);
process.on('SIGHUP', finish);

fs.writeFileSync(`${reportPath}.ready`, `${process.pid}\n`);
