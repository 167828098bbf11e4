/*
 * hmv_protocol.c - encoder, decoder and incremental parser of the harmonav
 * wire protocol (see hmv_protocol.h and docs/protocol.md).
 *
 * Written for both SDCC (pic16) and hosted compilers: 8-bit sizes, no
 * library calls, no 64-bit arithmetic, no recursion.
 */
#include "hmv_protocol.h"

/* ---- little-endian helpers ------------------------------------------------ */
void hmv_put_u16(uint8_t HMV_NEAR *p, uint16_t v)
{
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)(v >> 8);
}

void hmv_put_u32(uint8_t HMV_NEAR *p, uint32_t v)
{
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)((v >> 8) & 0xFFu);
    p[2] = (uint8_t)((v >> 16) & 0xFFu);
    p[3] = (uint8_t)(v >> 24);
}

uint16_t hmv_get_u16(const uint8_t HMV_NEAR *p) { return (uint16_t)((uint16_t)p[0] | ((uint16_t)p[1] << 8)); }

uint32_t hmv_get_u32(const uint8_t HMV_NEAR *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

/* ---- CRC-16/CCITT-FALSE --------------------------------------------------
 * Byte-wise form of the MSB-first shift register with polynomial 0x1021
 * (x^16 + x^12 + x^5 + 1), equivalent to eight bit steps:
 *     x = (crc >> 8) ^ byte;  x ^= x >> 4;
 *     crc = (crc << 8) ^ (x << 12) ^ (x << 5) ^ x
 * written on the two bytes of the register, so that the PIC does only 8-bit
 * operations. Checked against the bit-serial definition and the catalogue
 * check value 0x29B1 in the tests. */
#define HMV_CRC_STEP(hi, lo, byte, x)                                                                        \
    do {                                                                                                     \
        (x) = (uint8_t)((hi) ^ (byte));                                                                      \
        (x) ^= (uint8_t)((x) >> 4);                                                                          \
        (hi) = (uint8_t)((lo) ^ (uint8_t)((x) << 4) ^ (uint8_t)((x) >> 3));                                  \
        (lo) = (uint8_t)((uint8_t)((x) << 5) ^ (x));                                                         \
    } while (0)

uint16_t hmv_crc16_update(uint16_t crc, uint8_t byte)
{
    uint8_t hi = (uint8_t)(crc >> 8);
    uint8_t lo = (uint8_t)crc;
    uint8_t x;
    HMV_CRC_STEP(hi, lo, byte, x);
    return (uint16_t)(((uint16_t)hi << 8) | lo);
}

uint16_t hmv_crc16(const uint8_t HMV_NEAR *data, uint8_t len)
{
    uint8_t hi = (uint8_t)(HMV_CRC_INIT >> 8);
    uint8_t lo = (uint8_t)HMV_CRC_INIT;
    uint8_t x;
    uint8_t i;
    for (i = 0; i < len; i++) { HMV_CRC_STEP(hi, lo, data[i], x); }
    return (uint16_t)(((uint16_t)hi << 8) | lo);
}

/* ---- message table --------------------------------------------------------- */
uint8_t hmv_type_payload_len(uint8_t type)
{
    switch (type) {
    case HMV_MSG_PING: return HMV_LEN_PING;
    case HMV_MSG_SET_SPEED: return HMV_LEN_SET_SPEED;
    case HMV_MSG_GET_ENCODERS: return HMV_LEN_GET_ENCODERS;
    case HMV_MSG_STOP: return HMV_LEN_STOP;
    case HMV_MSG_SERVO_POWER: return HMV_LEN_SERVO_POWER;
    case HMV_MSG_SET_TIMEOUT: return HMV_LEN_SET_TIMEOUT;
    case HMV_MSG_GET_STATUS: return HMV_LEN_GET_STATUS;
    case HMV_MSG_RESET_ENCODERS: return HMV_LEN_RESET_ENCODERS;
    case HMV_MSG_SET_INTERBYTE: return HMV_LEN_SET_INTERBYTE;
    case HMV_MSG_ACK: return HMV_LEN_ACK;
    case HMV_MSG_VERSION: return HMV_LEN_VERSION;
    case HMV_MSG_ENCODERS: return HMV_LEN_ENCODERS;
    case HMV_MSG_STATUS: return HMV_LEN_STATUS;
    case HMV_MSG_ERROR: return HMV_LEN_ERROR;
    default: return 0xFFu;
    }
}

uint8_t hmv_type_known(uint8_t type) { return (uint8_t)(hmv_type_payload_len(type) != 0xFFu); }

#ifndef HMV_PROTOCOL_DEVICE
uint8_t hmv_reply_type(uint8_t request_type)
{
    if (request_type >= 0x80u || !hmv_type_known(request_type)) { return 0xFFu; }
    switch (request_type) {
    case HMV_MSG_PING: return HMV_MSG_VERSION;
    case HMV_MSG_GET_ENCODERS: return HMV_MSG_ENCODERS;
    case HMV_MSG_GET_STATUS: return HMV_MSG_STATUS;
    default: return HMV_MSG_ACK;
    }
}
#endif

/* ---- encoding --------------------------------------------------------------- */
uint8_t hmv_encode(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t type, uint8_t seq, const uint8_t HMV_NEAR *payload, uint8_t len)
{
    uint8_t i;
    uint8_t n;
    uint16_t crc;

    if (buf == 0 || len > HMV_MAX_PAYLOAD || (len > 0u && payload == 0)) { return 0; }
    n = HMV_FRAME_SIZE(len);
    if (cap < n) { return 0; }
    buf[0] = HMV_SOF;
    buf[1] = len;
    buf[2] = type;
    buf[3] = seq;
    for (i = 0; i < len; i++) { buf[HMV_HEADER_SIZE + i] = payload[i]; }
    crc = hmv_crc16(&buf[1], (uint8_t)(len + 3u));
    buf[HMV_HEADER_SIZE + len] = (uint8_t)(crc >> 8);
    buf[HMV_HEADER_SIZE + len + 1u] = (uint8_t)(crc & 0xFFu);
    return n;
}

#ifndef HMV_PROTOCOL_DEVICE
/* Request encoders: host side only (HMV_PROTOCOL_DEVICE leaves them out of
 * the firmware to save flash). */
uint8_t hmv_encode_ping(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq)
{
    return hmv_encode(buf, cap, HMV_MSG_PING, seq, 0, 0);
}

uint8_t hmv_encode_set_speed(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, int16_t left, int16_t right)
{
    uint8_t p[HMV_LEN_SET_SPEED];
    hmv_put_u16(&p[0], (uint16_t)left);
    hmv_put_u16(&p[2], (uint16_t)right);
    return hmv_encode(buf, cap, HMV_MSG_SET_SPEED, seq, p, HMV_LEN_SET_SPEED);
}

uint8_t hmv_encode_get_encoders(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq)
{
    return hmv_encode(buf, cap, HMV_MSG_GET_ENCODERS, seq, 0, 0);
}

uint8_t hmv_encode_stop(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq)
{
    return hmv_encode(buf, cap, HMV_MSG_STOP, seq, 0, 0);
}

uint8_t hmv_encode_servo_power(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint8_t on)
{
    uint8_t p[HMV_LEN_SERVO_POWER];
    p[0] = on;
    return hmv_encode(buf, cap, HMV_MSG_SERVO_POWER, seq, p, HMV_LEN_SERVO_POWER);
}

uint8_t hmv_encode_set_timeout(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint16_t timeout_ms)
{
    uint8_t p[HMV_LEN_SET_TIMEOUT];
    hmv_put_u16(p, timeout_ms);
    return hmv_encode(buf, cap, HMV_MSG_SET_TIMEOUT, seq, p, HMV_LEN_SET_TIMEOUT);
}

uint8_t hmv_encode_get_status(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq)
{
    return hmv_encode(buf, cap, HMV_MSG_GET_STATUS, seq, 0, 0);
}

uint8_t hmv_encode_reset_encoders(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq)
{
    return hmv_encode(buf, cap, HMV_MSG_RESET_ENCODERS, seq, 0, 0);
}

uint8_t hmv_encode_set_interbyte(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint16_t interbyte_ms)
{
    uint8_t p[HMV_LEN_SET_INTERBYTE];
    hmv_put_u16(p, interbyte_ms);
    return hmv_encode(buf, cap, HMV_MSG_SET_INTERBYTE, seq, p, HMV_LEN_SET_INTERBYTE);
}

#endif /* HMV_PROTOCOL_DEVICE */

uint8_t hmv_encode_ack(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint8_t acked_type)
{
    uint8_t p[HMV_LEN_ACK];
    p[0] = acked_type;
    return hmv_encode(buf, cap, HMV_MSG_ACK, seq, p, HMV_LEN_ACK);
}

uint8_t hmv_encode_version(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, const hmv_version_t HMV_NEAR *v)
{
    uint8_t p[HMV_LEN_VERSION];
    if (v == 0) { return 0; }
    p[0] = v->protocol;
    p[1] = v->fw_major;
    p[2] = v->fw_minor;
    p[3] = v->transports;
    hmv_put_u16(&p[4], v->boot_id);
    return hmv_encode(buf, cap, HMV_MSG_VERSION, seq, p, HMV_LEN_VERSION);
}

uint8_t hmv_encode_encoders(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, const hmv_encoders_t HMV_NEAR *e)
{
    uint8_t p[HMV_LEN_ENCODERS];
    if (e == 0) { return 0; }
    hmv_put_u32(&p[0], (uint32_t)e->left);
    hmv_put_u32(&p[4], (uint32_t)e->right);
    hmv_put_u32(&p[8], e->timestamp_us);
    hmv_put_u16(&p[12], e->boot_id);
    return hmv_encode(buf, cap, HMV_MSG_ENCODERS, seq, p, HMV_LEN_ENCODERS);
}

uint8_t hmv_encode_status(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, const hmv_status_t HMV_NEAR *s)
{
    uint8_t p[HMV_LEN_STATUS];
    if (s == 0) { return 0; }
    p[0] = s->flags;
    p[1] = s->reset_cause;
    hmv_put_u16(&p[2], s->timeout_ms);
    hmv_put_u16(&p[4], (uint16_t)s->speed_left);
    hmv_put_u16(&p[6], (uint16_t)s->speed_right);
    hmv_put_u16(&p[8], s->frames_ok);
    hmv_put_u16(&p[10], s->frames_bad);
    hmv_put_u16(&p[12], s->frames_unknown);
    hmv_put_u16(&p[14], s->timeouts);
    hmv_put_u16(&p[16], s->boot_id);
    hmv_put_u16(&p[18], s->rx_overflows);
    hmv_put_u16(&p[20], s->interbyte_ms);
    hmv_put_u16(&p[22], s->retries);
    return hmv_encode(buf, cap, HMV_MSG_STATUS, seq, p, HMV_LEN_STATUS);
}

uint8_t hmv_encode_error(uint8_t HMV_NEAR *buf, uint8_t cap, uint8_t seq, uint8_t code, uint8_t request_type)
{
    uint8_t p[HMV_LEN_ERROR];
    p[0] = code;
    p[1] = request_type;
    return hmv_encode(buf, cap, HMV_MSG_ERROR, seq, p, HMV_LEN_ERROR);
}

/* ---- payload decoding -------------------------------------------------------- */
static uint8_t check_frame(const hmv_frame_t HMV_NEAR *f, uint8_t type, uint8_t len)
{
    if (f == 0 || f->type != type || f->len != len) { return HMV_ERR_BAD_LENGTH; }
    return HMV_ERR_NONE;
}

uint8_t hmv_decode_set_speed(const hmv_frame_t HMV_NEAR *f, hmv_speed_t HMV_NEAR *out)
{
    uint8_t r = check_frame(f, HMV_MSG_SET_SPEED, HMV_LEN_SET_SPEED);
    if (r == HMV_ERR_NONE && out != 0) {
        out->left = (int16_t)hmv_get_u16(&f->payload[0]);
        out->right = (int16_t)hmv_get_u16(&f->payload[2]);
    }
    return r;
}

uint8_t hmv_decode_servo_power(const hmv_frame_t HMV_NEAR *f, uint8_t HMV_NEAR *on)
{
    uint8_t r = check_frame(f, HMV_MSG_SERVO_POWER, HMV_LEN_SERVO_POWER);
    if (r == HMV_ERR_NONE && on != 0) { *on = f->payload[0]; }
    return r;
}

uint8_t hmv_decode_set_timeout(const hmv_frame_t HMV_NEAR *f, uint16_t HMV_NEAR *timeout_ms)
{
    uint8_t r = check_frame(f, HMV_MSG_SET_TIMEOUT, HMV_LEN_SET_TIMEOUT);
    if (r == HMV_ERR_NONE && timeout_ms != 0) { *timeout_ms = hmv_get_u16(f->payload); }
    return r;
}

uint8_t hmv_decode_set_interbyte(const hmv_frame_t HMV_NEAR *f, uint16_t HMV_NEAR *interbyte_ms)
{
    uint8_t r = check_frame(f, HMV_MSG_SET_INTERBYTE, HMV_LEN_SET_INTERBYTE);
    if (r == HMV_ERR_NONE && interbyte_ms != 0) { *interbyte_ms = hmv_get_u16(f->payload); }
    return r;
}

#ifndef HMV_PROTOCOL_DEVICE
/* Reply decoders: host side only. */
uint8_t hmv_decode_ack(const hmv_frame_t HMV_NEAR *f, uint8_t HMV_NEAR *acked_type)
{
    uint8_t r = check_frame(f, HMV_MSG_ACK, HMV_LEN_ACK);
    if (r == HMV_ERR_NONE && acked_type != 0) { *acked_type = f->payload[0]; }
    return r;
}

uint8_t hmv_decode_version(const hmv_frame_t HMV_NEAR *f, hmv_version_t HMV_NEAR *out)
{
    uint8_t r = check_frame(f, HMV_MSG_VERSION, HMV_LEN_VERSION);
    if (r == HMV_ERR_NONE && out != 0) {
        out->protocol = f->payload[0];
        out->fw_major = f->payload[1];
        out->fw_minor = f->payload[2];
        out->transports = f->payload[3];
        out->boot_id = hmv_get_u16(&f->payload[4]);
    }
    return r;
}

uint8_t hmv_decode_encoders(const hmv_frame_t HMV_NEAR *f, hmv_encoders_t HMV_NEAR *out)
{
    uint8_t r = check_frame(f, HMV_MSG_ENCODERS, HMV_LEN_ENCODERS);
    if (r == HMV_ERR_NONE && out != 0) {
        out->left = (int32_t)hmv_get_u32(&f->payload[0]);
        out->right = (int32_t)hmv_get_u32(&f->payload[4]);
        out->timestamp_us = hmv_get_u32(&f->payload[8]);
        out->boot_id = hmv_get_u16(&f->payload[12]);
    }
    return r;
}

uint8_t hmv_decode_status(const hmv_frame_t HMV_NEAR *f, hmv_status_t HMV_NEAR *out)
{
    uint8_t r = check_frame(f, HMV_MSG_STATUS, HMV_LEN_STATUS);
    if (r == HMV_ERR_NONE && out != 0) {
        out->flags = f->payload[0];
        out->reset_cause = f->payload[1];
        out->timeout_ms = hmv_get_u16(&f->payload[2]);
        out->speed_left = (int16_t)hmv_get_u16(&f->payload[4]);
        out->speed_right = (int16_t)hmv_get_u16(&f->payload[6]);
        out->frames_ok = hmv_get_u16(&f->payload[8]);
        out->frames_bad = hmv_get_u16(&f->payload[10]);
        out->frames_unknown = hmv_get_u16(&f->payload[12]);
        out->timeouts = hmv_get_u16(&f->payload[14]);
        out->boot_id = hmv_get_u16(&f->payload[16]);
        out->rx_overflows = hmv_get_u16(&f->payload[18]);
        out->interbyte_ms = hmv_get_u16(&f->payload[20]);
        out->retries = hmv_get_u16(&f->payload[22]);
    }
    return r;
}

uint8_t hmv_decode_error(const hmv_frame_t HMV_NEAR *f, hmv_error_t HMV_NEAR *out)
{
    uint8_t r = check_frame(f, HMV_MSG_ERROR, HMV_LEN_ERROR);
    if (r == HMV_ERR_NONE && out != 0) {
        out->code = f->payload[0];
        out->request_type = f->payload[1];
    }
    return r;
}
#endif /* HMV_PROTOCOL_DEVICE */

/* ---- incremental parser --------------------------------------------------------
 * Invariant: count <= HMV_MAX_FRAME, start + count <= HMV_PARSER_BUF. The unconsumed bytes are
 * buf[start .. start+count-1]; buf[start] is either a start byte (the current
 * candidate frame) or not yet examined. `need` is a lower bound of the count at
 * which parse() can do anything: count + 1 while fewer than two bytes are held,
 * the candidate's frame size once its LEN is known, 0 when unknown. */
void hmv_parser_init(hmv_parser_t HMV_NEAR *p)
{
    uint8_t i;
    uint8_t HMV_NEAR *s = (uint8_t HMV_NEAR *)p;
    for (i = 0; i < (uint8_t)sizeof(hmv_parser_t); i++) { s[i] = 0; }
    p->need = 1;
}

/* Consume n (<= count) bytes from the front. */
#define HMV_DROP(p, n)                                                                                       \
    do {                                                                                                     \
        (p)->start = (uint8_t)((p)->start + (n));                                                            \
        (p)->count = (uint8_t)((p)->count - (n));                                                            \
        if ((p)->count == 0u) { (p)->start = 0; }                                                            \
    } while (0)

uint8_t hmv_parser_push(hmv_parser_t HMV_NEAR *p, uint8_t byte)
{
    uint8_t ok = 1;
    uint8_t i;
    if (p->count == 0u) {
        /* Between frames: a byte that cannot start one is skipped at once
         * (what parse() would do with it), a start byte opens a candidate. */
        if (byte != HMV_SOF) {
            p->stats.bytes_skipped++;
            return 1;
        }
        p->start = 0;
        p->buf[0] = byte;
        p->count = 1;
        p->need = 2;
        return 1;
    }
    if (p->count == 1u && byte > HMV_MAX_PAYLOAD) {
        /* The candidate's LEN is impossible: what parse() would do at once
         * (drop its start byte; this byte is a new candidate or skipped). */
        p->stats.length_errors++;
        p->drops++;
        if (byte == HMV_SOF) {
            p->buf[0] = byte;
            p->start = 0;
            p->need = 2;
            return 1;
        }
        p->stats.bytes_skipped++;
        p->count = 0;
        p->start = 0;
        p->need = 1;
        return 1;
    }
    if (p->count >= HMV_MAX_FRAME) {
        /* A frame's worth held and never drained: lose the oldest byte. */
        p->stats.overflows++;
        ok = 0;
        HMV_DROP(p, 1u);
        p->need = 0; /* a new candidate at the front */
    }
    if ((uint8_t)(p->start + p->count) >= HMV_PARSER_BUF) {
        /* Move the unconsumed bytes to the front. */
        uint8_t HMV_NEAR *dst = p->buf;
        const uint8_t HMV_NEAR *src = &p->buf[p->start];
        for (i = p->count; i != 0u; i--) { *dst++ = *src++; }
        p->start = 0;
    }
    p->buf[(uint8_t)(p->start + p->count)] = byte;
    p->count++;
    return ok;
}

/* 1 if the CRC of the n bytes at f (LEN, TYPE, SEQ, payload) equals the two
 * bytes that follow them. */
static uint8_t crc_matches(const uint8_t HMV_NEAR *f, uint8_t n)
{
    uint8_t hi = (uint8_t)(HMV_CRC_INIT >> 8);
    uint8_t lo = (uint8_t)HMV_CRC_INIT;
    uint8_t x;
    do {
        HMV_CRC_STEP(hi, lo, *f, x);
        f++;
    } while (--n != 0u);
    return (uint8_t)(f[0] == hi && f[1] == lo);
}

/* One parsing step. Returns 1 if a frame was written to out, 0 if more bytes
 * are needed (the buffer then starts with an incomplete candidate or is empty). */
static uint8_t parse(hmv_parser_t HMV_NEAR *p, hmv_frame_t HMV_NEAR *out)
{
    uint8_t len;
    uint8_t total;
    uint8_t i;
    uint8_t HMV_NEAR *f;

    for (;;) {
        while (p->count > 0u && p->buf[p->start] != HMV_SOF) {
            p->stats.bytes_skipped++;
            HMV_DROP(p, 1u);
        }
        if (p->count < 2u) {
            p->need = (uint8_t)(p->count + 1u);
            return 0;
        }
        f = &p->buf[p->start];
        len = f[1];
        if (len > HMV_MAX_PAYLOAD) {
            p->stats.length_errors++;
            p->drops++;
            HMV_DROP(p, 1u);
            continue;
        }
        total = HMV_FRAME_SIZE(len);
        if (p->count < total) {
            p->need = total;
            return 0;
        }
        if (!crc_matches(&f[1], (uint8_t)(len + 3u))) {
            p->stats.crc_errors++;
            p->drops++;
            HMV_DROP(p, 1u);
            continue;
        }
        if (!hmv_type_known(f[2])) {
            /* The CRC vouches for the framing: skip the whole frame. */
            p->stats.unknown_type++;
            p->drops++;
            HMV_DROP(p, total);
            continue;
        }
        if (out != 0) {
            out->type = f[2];
            out->seq = f[3];
            out->len = len;
            for (i = 0; i < len; i++) { out->payload[i] = f[HMV_HEADER_SIZE + i]; }
        }
        p->stats.frames_ok++;
        HMV_DROP(p, total);
        p->need = 0; /* what follows is examined by the next call */
        return 1;
    }
}

uint8_t hmv_parser_next(hmv_parser_t HMV_NEAR *p, hmv_frame_t HMV_NEAR *out) { return parse(p, out); }

uint8_t hmv_parser_flush(hmv_parser_t HMV_NEAR *p, hmv_frame_t HMV_NEAR *out)
{
    for (;;) {
        if (parse(p, out)) { return 1; }
        if (p->count == 0u) { return 0; }
        /* buf[start] is the start byte of an incomplete candidate. */
        p->stats.truncated++;
        p->drops++;
        HMV_DROP(p, 1u);
    }
}

uint8_t hmv_parser_pending(const hmv_parser_t HMV_NEAR *p) { return p->count; }

hmv_counter_t hmv_parser_errors(const hmv_parser_t HMV_NEAR *p)
{
    return (hmv_counter_t)(p->stats.crc_errors + p->stats.length_errors + p->stats.truncated);
}
