// What the peer scripts share: node-mavlink's message registry (minimal + common + standard
// dialects, node-mavlink's own definitions and CRC_EXTRA values, not StripPilot's) and a JSON form
// of a message's fields that the C++ tests read and write (tests/peer/peer_json.h): the XML field
// names (node-mavlink's FIELDS[].source), integers as numbers, floats as their IEEE-754 bits
// ("0x3fc00000", so NaN and -0 compare exactly), char[] as a string of its bytes up to the first
// NUL (one character per byte), uint8_t[] as an array of numbers.

import mavlink from 'node-mavlink';

const { minimal, common, standard } = mavlink;

export const { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2 } = mavlink;

/// Message classes by msgid.
export const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY, ...standard.REGISTRY };

/// Message classes by MAVLink name ("MISSION_ITEM_INT").
export const BY_NAME = Object.fromEntries(Object.values(REGISTRY).map((c) => [c.MSG_NAME, c]));

const f32 = Buffer.alloc(4);

export function floatBits(value) {
    f32.writeFloatLE(value, 0);
    return '0x' + f32.readUInt32LE(0).toString(16).padStart(8, '0');
}

export function floatFromBits(hex) {
    f32.writeUInt32LE(Number.parseInt(hex, 16), 0);
    return f32.readFloatLE(0);
}

/// The fields of `data` (an instance of `clazz`) as { xml_name: value }.
export function fieldsToJson(clazz, data) {
    const out = {};
    for (const field of clazz.FIELDS) {
        const value = data[field.name];
        if (field.type === 'float')
            out[field.source] = floatBits(value);
        else if (field.type.endsWith('[]') && field.type !== 'char[]')
            out[field.source] = Array.from(value);
        else if (typeof value === 'bigint')
            out[field.source] = value.toString();
        else
            out[field.source] = value;
    }
    return out;
}

/// An instance of `clazz` with the fields of `json` ({ xml_name: value }); every field must be given.
export function fieldsFromJson(clazz, json) {
    const data = new clazz();
    for (const field of clazz.FIELDS) {
        if (!(field.source in json))
            throw new Error(`${clazz.MSG_NAME}: no value for field ${field.source}`);
        const value = json[field.source];
        data[field.name] = field.type === 'float' ? floatFromBits(value) : value;
    }
    const extra = Object.keys(json).filter((k) => !clazz.FIELDS.some((f) => f.source === k));
    if (extra.length > 0)
        throw new Error(`${clazz.MSG_NAME} has no field ${extra.join(', ')}`);
    return data;
}

/// Feeds `input` (a readable byte stream) through node-mavlink's splitter and parser; calls
/// onPacket(packet) for every frame that passed its CRC check. Returns the splitter, whose
/// validPackages / invalidPackages / unknownPackagesCount count what it saw.
export function parseStream(input, onPacket, onCrcError) {
    const splitter = new MavLinkPacketSplitter({}, { onCrcError });
    const parser = new MavLinkPacketParser();
    input.pipe(splitter).pipe(parser);
    parser.on('data', onPacket);
    return { splitter, parser };
}
