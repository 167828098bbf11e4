/* test_protocol.c - wire protocol: CRC, encoders, decoders, parser. */
#include <stdint.h>
#include <string.h>
#include "check.h"
#include "crc_ref.h"
#include "hmv_protocol.h"

static uint32_t rng = 12345u;
static uint32_t rnd(void)
{
    rng = rng * 1664525u + 1013904223u;
    return rng >> 8;
}

static void test_crc_check_value(void)
{
    /* Catalogue check value of CRC-16/CCITT-FALSE. */
    const uint8_t s[] = "123456789";
    CHECK_EQ(hmv_crc16(s, 9), 0x29B1);
    CHECK_EQ(crc_ref(s, 9), 0x29B1);
    CHECK_EQ(hmv_crc16(s, 0), 0xFFFF);
}

static void test_crc_matches_bitwise(void)
{
    uint8_t d[64];
    for (int k = 0; k < 2000; k++) {
        uint8_t n = (uint8_t)(rnd() % 64);
        for (int i = 0; i < n; i++) d[i] = (uint8_t)rnd();
        if (hmv_crc16(d, n) != crc_ref(d, n)) {
            CHECK(0);
            return;
        }
    }
    CHECK(1);
}

static void test_encode_matches_definition(void)
{
    uint8_t a[HMV_MAX_FRAME], b[HMV_MAX_FRAME], pl[4];
    /* SET_SPEED left = -300, right = 0x1234, little-endian two's complement. */
    pl[0] = 0xD4;
    pl[1] = 0xFE;
    pl[2] = 0x34;
    pl[3] = 0x12;
    size_t nb = frame_ref(b, 0x02, 7, pl, 4);
    uint8_t na = hmv_encode_set_speed(a, sizeof a, 7, -300, 0x1234);
    CHECK_EQ(na, nb);
    CHECK(memcmp(a, b, nb) == 0);
    nb = frame_ref(b, 0x01, 0xFF, NULL, 0);
    na = hmv_encode_ping(a, sizeof a, 0xFF);
    CHECK_EQ(na, 6);
    CHECK(memcmp(a, b, nb) == 0);
    CHECK_EQ(a[0], 0xA5);
    CHECK_EQ(a[1], 0);
    CHECK_EQ(a[2], 0x01);
    CHECK_EQ(a[3], 0xFF);
}

static void test_encode_bounds(void)
{
    uint8_t buf[40];
    uint8_t pl[HMV_MAX_PAYLOAD + 1] = {0};
    memset(buf, 0xEE, sizeof buf);
    /* Too small a buffer: nothing written. */
    CHECK_EQ(hmv_encode_set_speed(buf, 9, 1, 1, 1), 0);
    CHECK_EQ(buf[0], 0xEE);
    CHECK_EQ(hmv_encode_set_speed(buf, 10, 1, 1, 1), 10);
    CHECK_EQ(buf[10], 0xEE);
    CHECK_EQ(hmv_encode(buf, 40, 0x01, 0, pl, HMV_MAX_PAYLOAD + 1), 0); /* payload too long */
    CHECK_EQ(hmv_encode(buf, 40, 0x01, 0, NULL, 3), 0); /* NULL payload */
    CHECK_EQ(hmv_encode(NULL, 40, 0x01, 0, NULL, 0), 0);
    CHECK_EQ(hmv_encode(buf, 40, 0x83, 0, pl, HMV_MAX_PAYLOAD), HMV_MAX_FRAME);
    CHECK_EQ(HMV_MAX_FRAME, 30);
}

static uint8_t parse_all(hmv_parser_t *p, const uint8_t *d, size_t n, hmv_frame_t *frames, int max)
{
    int k = 0;
    hmv_frame_t f;
    for (size_t i = 0; i < n; i++) {
        hmv_parser_push(p, d[i]);
        while (hmv_parser_next(p, &f)) {
            if (k < max) frames[k] = f;
            k++;
        }
    }
    return (uint8_t)k;
}

static void test_round_trips(void)
{
    uint8_t buf[HMV_MAX_FRAME];
    hmv_parser_t p;
    hmv_frame_t f[2];
    hmv_parser_init(&p);

    hmv_encoders_t e = {-123456789, 2000000001, 0xDEADBEEFu, 0xBEEF}, e2;
    uint8_t n = hmv_encode_encoders(buf, sizeof buf, 9, &e);
    CHECK_EQ(n, 20);
    CHECK_EQ(parse_all(&p, buf, n, f, 2), 1);
    CHECK_EQ(f[0].type, HMV_MSG_ENCODERS);
    CHECK_EQ(f[0].seq, 9);
    CHECK_EQ(hmv_decode_encoders(&f[0], &e2), HMV_ERR_NONE);
    CHECK_EQ(e2.left, e.left);
    CHECK_EQ(e2.right, e.right);
    CHECK_EQ(e2.timestamp_us, e.timestamp_us);
    CHECK_EQ(e2.boot_id, 0xBEEF);

    hmv_status_t s = {0x0B, HMV_RESET_WATCHDOG, 750, -500, 499, 65535, 2, 3, 4, 0xA55A, 77, 5, 9}, s2;
    n = hmv_encode_status(buf, sizeof buf, 10, &s);
    CHECK_EQ(parse_all(&p, buf, n, f, 2), 1);
    CHECK_EQ(hmv_decode_status(&f[0], &s2), HMV_ERR_NONE);
    CHECK(memcmp(&s, &s2, sizeof s) == 0);

    hmv_version_t v = {HMV_PROTOCOL_VERSION, 2, 3, 3, 4321}, v2;
    n = hmv_encode_version(buf, sizeof buf, 11, &v);
    CHECK_EQ(parse_all(&p, buf, n, f, 2), 1);
    CHECK_EQ(hmv_decode_version(&f[0], &v2), HMV_ERR_NONE);
    CHECK(memcmp(&v, &v2, sizeof v) == 0);

    hmv_error_t er;
    n = hmv_encode_error(buf, sizeof buf, 12, HMV_ERR_RANGE, HMV_MSG_SET_SPEED);
    CHECK_EQ(parse_all(&p, buf, n, f, 2), 1);
    CHECK_EQ(hmv_decode_error(&f[0], &er), HMV_ERR_NONE);
    CHECK_EQ(er.code, HMV_ERR_RANGE);
    CHECK_EQ(er.request_type, HMV_MSG_SET_SPEED);

    uint8_t acked = 0;
    n = hmv_encode_ack(buf, sizeof buf, 13, HMV_MSG_STOP);
    CHECK_EQ(parse_all(&p, buf, n, f, 2), 1);
    CHECK_EQ(hmv_decode_ack(&f[0], &acked), HMV_ERR_NONE);
    CHECK_EQ(acked, HMV_MSG_STOP);
    /* Wrong decoder for the type. */
    CHECK_EQ(hmv_decode_error(&f[0], &er), HMV_ERR_BAD_LENGTH);

    hmv_speed_t sp;
    n = hmv_encode_set_speed(buf, sizeof buf, 14, -500, 500);
    CHECK_EQ(parse_all(&p, buf, n, f, 2), 1);
    CHECK_EQ(hmv_decode_set_speed(&f[0], &sp), HMV_ERR_NONE);
    CHECK_EQ(sp.left, -500);
    CHECK_EQ(sp.right, 500);

    uint16_t ms = 0;
    n = hmv_encode_set_timeout(buf, sizeof buf, 15, 60000);
    CHECK_EQ(parse_all(&p, buf, n, f, 2), 1);
    CHECK_EQ(hmv_decode_set_timeout(&f[0], &ms), HMV_ERR_NONE);
    CHECK_EQ(ms, 60000);

    uint8_t on = 9;
    n = hmv_encode_servo_power(buf, sizeof buf, 16, 1);
    CHECK_EQ(parse_all(&p, buf, n, f, 2), 1);
    CHECK_EQ(hmv_decode_servo_power(&f[0], &on), HMV_ERR_NONE);
    CHECK_EQ(on, 1);

    CHECK_EQ(p.stats.frames_ok, 8);
    CHECK_EQ(hmv_parser_errors(&p), 0);
    CHECK_EQ(p.stats.bytes_skipped, 0);
}

static void test_parser_noise_and_errors(void)
{
    uint8_t s[200];
    size_t n = 0;
    hmv_parser_t p;
    hmv_frame_t f[8];
    hmv_parser_init(&p);

    /* 3 noise bytes */
    s[n++] = 0x00;
    s[n++] = 0x11;
    s[n++] = 0x22;
    /* valid ping seq 1 */
    n += hmv_encode_ping(s + n, 40, 1);
    /* corrupted get_status (CRC byte flipped) */
    size_t c = n;
    n += hmv_encode_get_status(s + n, 40, 2);
    s[n - 1] ^= 0x01;
    /* start byte with LEN = 200 */
    s[n++] = 0xA5;
    s[n++] = 200;
    /* valid frame of an unknown type 0x42 */
    uint8_t pl[3] = {1, 2, 3};
    n += hmv_encode(s + n, 40, 0x42, 3, pl, 3);
    /* valid stop seq 4 */
    n += hmv_encode_stop(s + n, 40, 4);

    uint8_t k = parse_all(&p, s, n, f, 8);
    CHECK_EQ(k, 2);
    CHECK_EQ(f[0].type, HMV_MSG_PING);
    CHECK_EQ(f[0].seq, 1);
    CHECK_EQ(f[1].type, HMV_MSG_STOP);
    CHECK_EQ(f[1].seq, 4);
    CHECK_EQ(p.stats.crc_errors, 1);
    CHECK_EQ(p.stats.length_errors, 1);
    CHECK_EQ(p.stats.unknown_type, 1);
    CHECK_EQ(p.stats.frames_ok, 2);
    /* noise 3, corrupted frame minus its SOF (5), the 200 byte */
    CHECK_EQ(p.stats.bytes_skipped, 3 + 5 + 1);
    CHECK_EQ(hmv_parser_pending(&p), 0);
    (void)c;
}

static void test_parser_frame_hidden_in_bogus_frame(void)
{
    /* A stray start byte with a plausible LEN swallows the start of the
     * valid frame after it; the parser must find the valid frame anyway. */
    uint8_t s[64];
    size_t n = 0;
    hmv_parser_t p;
    hmv_frame_t f[4];
    hmv_parser_init(&p);
    s[n++] = 0xA5;
    s[n++] = 0x10;
    s[n++] = 0x03;
    n += hmv_encode_ping(s + n, 40, 77);
    n += hmv_encode_get_encoders(s + n, 40, 78);
    /* The bogus candidate needs 22 bytes; 3 + 6 + 6 = 15 are there. */
    uint8_t k = parse_all(&p, s, n, f, 4);
    CHECK_EQ(k, 0);
    CHECK(hmv_parser_pending(&p) > 0);
    /* The link goes idle: flush gives both frames back. */
    hmv_frame_t g;
    int got = 0;
    while (hmv_parser_flush(&p, &g)) {
        if (got < 4) f[got] = g;
        got++;
    }
    CHECK_EQ(got, 2);
    CHECK_EQ(f[0].seq, 77);
    CHECK_EQ(f[1].seq, 78);
    CHECK_EQ(p.stats.truncated, 1);
    CHECK_EQ(hmv_parser_pending(&p), 0);

    /* Same, but more bytes arrive instead of an idle gap: the bogus frame
     * completes with a bad CRC and the scan restarts inside it. */
    hmv_parser_init(&p);
    n = 0;
    s[n++] = 0xA5;
    s[n++] = 0x04;
    s[n++] = 0x03;
    n += hmv_encode_ping(s + n, 40, 5);
    n += hmv_encode_set_speed(s + n, 40, 6, 100, -100);
    k = parse_all(&p, s, n, f, 4);
    CHECK_EQ(k, 2);
    CHECK_EQ(f[0].seq, 5);
    CHECK_EQ(f[1].seq, 6);
    CHECK_EQ(p.stats.crc_errors, 1);
}

static void test_parser_byte_by_byte_and_truncation(void)
{
    uint8_t s[64];
    hmv_parser_t p;
    hmv_frame_t f;
    hmv_parser_init(&p);
    uint8_t n = hmv_encode_set_timeout(s, sizeof s, 3, 1000);
    for (uint8_t i = 0; i + 1 < n; i++) {
        hmv_parser_push(&p, s[i]);
        CHECK_EQ(hmv_parser_next(&p, &f), 0);
    }
    hmv_parser_push(&p, s[n - 1]);
    CHECK_EQ(hmv_parser_next(&p, &f), 1);
    CHECK_EQ(f.type, HMV_MSG_SET_TIMEOUT);
    CHECK_EQ(hmv_parser_next(&p, &f), 0);

    /* Truncated frame, then silence. */
    for (uint8_t i = 0; i < 5; i++) hmv_parser_push(&p, s[i]);
    CHECK_EQ(hmv_parser_next(&p, &f), 0);
    CHECK_EQ(hmv_parser_flush(&p, &f), 0);
    CHECK_EQ(p.stats.truncated, 1);
    CHECK_EQ(hmv_parser_pending(&p), 0);
}

static void test_parser_overflow(void)
{
    hmv_parser_t p;
    hmv_frame_t f;
    hmv_parser_init(&p);
    /* Push 100 bytes of a long candidate (LEN 24) without draining: the
     * buffer keeps the newest ones. (0xA5 bytes alone no longer fill it:
     * push() drops a candidate whose LEN is impossible by itself.) */
    uint8_t ok = 1;
    for (int i = 0; i < 100; i++) ok &= hmv_parser_push(&p, i == 0 ? 0xA5 : (i == 1 ? 24 : 0));
    CHECK_EQ(ok, 0);
    CHECK(p.stats.overflows > 0);
    CHECK(hmv_parser_pending(&p) <= HMV_MAX_FRAME);
    while (hmv_parser_flush(&p, &f)) {}
    CHECK_EQ(hmv_parser_pending(&p), 0);
    /* Still works afterwards. */
    uint8_t s[8];
    uint8_t n = hmv_encode_ping(s, sizeof s, 1);
    int got = 0;
    for (uint8_t i = 0; i < n; i++) {
        hmv_parser_push(&p, s[i]);
        while (hmv_parser_next(&p, &f)) got++;
    }
    CHECK_EQ(got, 1);
}

static void test_type_table(void)
{
    int known = 0;
    for (int t = 0; t < 256; t++) known += hmv_type_known((uint8_t)t);
    CHECK_EQ(known, 14);
    CHECK_EQ(hmv_type_payload_len(HMV_MSG_ENCODERS), 14);
    CHECK_EQ(hmv_type_payload_len(HMV_MSG_STATUS), 24);
    CHECK_EQ(hmv_type_payload_len(HMV_MSG_SET_INTERBYTE), 2);
    CHECK_EQ(hmv_reply_type(HMV_MSG_PING), HMV_MSG_VERSION);
    CHECK_EQ(hmv_reply_type(HMV_MSG_GET_ENCODERS), HMV_MSG_ENCODERS);
    CHECK_EQ(hmv_reply_type(HMV_MSG_GET_STATUS), HMV_MSG_STATUS);
    CHECK_EQ(hmv_reply_type(HMV_MSG_SET_INTERBYTE), HMV_MSG_ACK);
    CHECK_EQ(hmv_reply_type(HMV_MSG_ACK), 0xFF);
    CHECK_EQ(hmv_reply_type(0x55), 0xFF);
    CHECK_EQ(hmv_type_payload_len(0x55), 0xFF);
}

int main(void)
{
    RUN(test_crc_check_value);
    RUN(test_crc_matches_bitwise);
    RUN(test_encode_matches_definition);
    RUN(test_encode_bounds);
    RUN(test_round_trips);
    RUN(test_parser_noise_and_errors);
    RUN(test_parser_frame_hidden_in_bogus_frame);
    RUN(test_parser_byte_by_byte_and_truncation);
    RUN(test_parser_overflow);
    RUN(test_type_table);
    return check_summary("test_protocol");
}
