/* test_app.c - request handling through a link, against a fake board. */
#include <stdint.h>
#include <string.h>
#include "app.h"
#include "fw_config.h"
#include "check.h"
#include "fake_board.h"
#include "hmv_protocol.h"

/* Replies sent on the link, parsed back with a host-side parser. */
static hmv_parser_t host;
static hmv_frame_t replies[16];
static int n_replies;
void board_link_send(uint8_t id, const uint8_t HMV_NEAR *d, uint8_t n)
{
    CHECK_EQ(id, 7);
    hmv_frame_t f;
    for (uint8_t i = 0; i < n; i++) {
        hmv_parser_push(&host, d[i]);
        while (hmv_parser_next(&host, &f)) {
            if (n_replies < 16) replies[n_replies] = f;
            n_replies++;
        }
    }
}

static app_link_t link_;
static void reset(void)
{
    memset(&board, 0, sizeof board);
    board.boot_id = 0x1234;
    hmv_parser_init(&host);
    n_replies = 0;
    app_init(HMV_RESET_MCLR, HMV_TRANSPORT_UART);
    app_link_init(&link_, 7);
}

static void send_bytes(const uint8_t *d, uint8_t n)
{
    app_link_heard(&link_, board.now);
    for (uint8_t i = 0; i < n; i++) app_link_rx(&link_, d[i]);
}

/* Send one request and return its reply (asserting there is exactly one). */
static hmv_frame_t *request(const uint8_t *d, uint8_t n)
{
    int before = n_replies;
    send_bytes(d, n);
    CHECK_EQ(n_replies, before + 1);
    return n_replies > before ? &replies[before < 16 ? before : 15] : &replies[0];
}

static void test_ping(void)
{
    uint8_t b[32];
    reset();
    hmv_frame_t *r = request(b, hmv_encode_ping(b, sizeof b, 42));
    hmv_version_t v;
    CHECK_EQ(r->seq, 42);
    CHECK_EQ(hmv_decode_version(r, &v), HMV_ERR_NONE);
    CHECK_EQ(v.protocol, HMV_PROTOCOL_VERSION);
    CHECK_EQ(v.transports, HMV_TRANSPORT_UART);
    CHECK_EQ(v.boot_id, 0x1234);
}

#define MS(x) ((uint32_t)(x) * FW_TICKS_PER_MS)
static void advance(uint32_t ticks)
{
    board.now += ticks;
    app_poll();
    app_link_idle(&link_);
}

static uint8_t ack_of(hmv_frame_t *r)
{
    uint8_t t = 0;
    return hmv_decode_ack(r, &t) == HMV_ERR_NONE ? t : 0xEE;
}
static uint8_t err_of(hmv_frame_t *r)
{
    hmv_error_t e = {0, 0};
    return hmv_decode_error(r, &e) == HMV_ERR_NONE ? e.code : 0xEE;
}

static void test_speed_power_and_errors(void)
{
    uint8_t b[32];
    reset();
    CHECK_EQ(board.left_us, 1500);
    CHECK_EQ(board.right_us, 1500);
    CHECK_EQ(board.power, 0);
    /* Motion with the servos unpowered is refused. */
    hmv_frame_t *r = request(b, hmv_encode_set_speed(b, sizeof b, 1, 100, 100));
    CHECK_EQ(err_of(r), HMV_ERR_POWER_OFF);
    CHECK(app.flags & HMV_STATUS_ERROR_STOP);
    r = request(b, hmv_encode_servo_power(b, sizeof b, 2, 1));
    CHECK_EQ(ack_of(r), HMV_MSG_SERVO_POWER);
    CHECK_EQ(board.power, 1);
    r = request(b, hmv_encode_set_speed(b, sizeof b, 3, 200, -100));
    CHECK_EQ(ack_of(r), HMV_MSG_SET_SPEED);
    CHECK_EQ(board.left_us, 1700);  /* left not reversed */
    CHECK_EQ(board.right_us, 1600); /* right mounted mirrored: -100 -> 1600 */
    CHECK_EQ(app.flags & HMV_STATUS_ERROR_STOP, 0);
    CHECK_EQ(enc_left.dir, 1);
    CHECK_EQ(enc_right.dir, -1);
    /* Out of range: error and wheels stopped. */
    r = request(b, hmv_encode_set_speed(b, sizeof b, 4, 501, 0));
    CHECK_EQ(err_of(r), HMV_ERR_RANGE);
    CHECK_EQ(board.left_us, 1500);
    CHECK_EQ(board.right_us, 1500);
    r = request(b, hmv_encode_set_speed(b, sizeof b, 5, -500, 500));
    CHECK_EQ(ack_of(r), HMV_MSG_SET_SPEED);
    CHECK_EQ(board.left_us, 1000);
    CHECK_EQ(board.right_us, 1000);
    r = request(b, hmv_encode_stop(b, sizeof b, 6));
    CHECK_EQ(ack_of(r), HMV_MSG_STOP);
    CHECK_EQ(board.left_us, 1500);
    r = request(b, hmv_encode_servo_power(b, sizeof b, 7, 2));
    CHECK_EQ(err_of(r), HMV_ERR_RANGE);
    r = request(b, hmv_encode_set_timeout(b, sizeof b, 8, 19));
    CHECK_EQ(err_of(r), HMV_ERR_RANGE);
    r = request(b, hmv_encode_set_timeout(b, sizeof b, 9, 60001));
    CHECK_EQ(err_of(r), HMV_ERR_RANGE);
    /* A reply type sent to the base, and a known request with a bad length. */
    uint8_t pl[4] = {0};
    r = request(b, hmv_encode(b, sizeof b, HMV_MSG_ACK, 10, pl, 1));
    CHECK_EQ(err_of(r), HMV_ERR_NOT_REQUEST);
    r = request(b, hmv_encode(b, sizeof b, HMV_MSG_SET_SPEED, 11, pl, 3));
    CHECK_EQ(err_of(r), HMV_ERR_BAD_LENGTH);
    CHECK_EQ(r->seq, 11);
    /* Power off stops. */
    r = request(b, hmv_encode_set_speed(b, sizeof b, 12, 50, 50));
    CHECK_EQ(ack_of(r), HMV_MSG_SET_SPEED);
    r = request(b, hmv_encode_servo_power(b, sizeof b, 13, 0));
    CHECK_EQ(board.power, 0);
    CHECK_EQ(board.left_us, 1500);
}

static void test_timeout_stop(void)
{
    uint8_t b[32];
    reset();
    request(b, hmv_encode_servo_power(b, sizeof b, 1, 1));
    hmv_frame_t *r = request(b, hmv_encode_set_timeout(b, sizeof b, 2, 100));
    CHECK_EQ(ack_of(r), HMV_MSG_SET_TIMEOUT);
    request(b, hmv_encode_set_speed(b, sizeof b, 3, 300, 300));
    CHECK_EQ(board.left_us, 1800);
    advance(MS(80));
    CHECK_EQ(board.left_us, 1800);                              /* 80 ms */
    request(b, hmv_encode_set_speed(b, sizeof b, 4, 300, 300)); /* refresh */
    advance(MS(80));
    CHECK_EQ(board.left_us, 1800);
    /* Polling the encoders does not keep the wheels going. */
    request(b, hmv_encode_get_encoders(b, sizeof b, 5));
    advance(MS(20) - 1);
    CHECK_EQ(board.left_us, 1800); /* 1 tick before the deadline */
    CHECK_EQ(app.timeouts, 0);
    advance(1);
    CHECK_EQ(board.left_us, 1500);
    CHECK_EQ(board.right_us, 1500);
    CHECK(app.flags & HMV_STATUS_TIMED_OUT);
    CHECK_EQ(app.timeouts, 1);
    hmv_status_t st;
    r = request(b, hmv_encode_get_status(b, sizeof b, 6));
    CHECK_EQ(hmv_decode_status(r, &st), HMV_ERR_NONE);
    CHECK(st.flags & HMV_STATUS_TIMED_OUT);
    CHECK(st.flags & HMV_STATUS_SERVO_POWER);
    CHECK_EQ(st.timeout_ms, 100);
    CHECK_EQ(st.timeouts, 1);
    CHECK_EQ(st.speed_left, 0);
    CHECK_EQ(st.frames_ok, 6);
    /* The next speed command clears the flag. */
    request(b, hmv_encode_set_speed(b, sizeof b, 7, 10, 10));
    CHECK_EQ(app.flags & HMV_STATUS_TIMED_OUT, 0);
}

static void test_encoders_and_link_errors(void)
{
    uint8_t b[64];
    reset();
    request(b, hmv_encode_servo_power(b, sizeof b, 1, 1));
    request(b, hmv_encode_set_speed(b, sizeof b, 2, 100, -100));
    for (int i = 0; i < 7; i++) ENC_PULSE(enc_left);
    for (int i = 0; i < 3; i++) ENC_PULSE(enc_right);
    board.now_us = 123456;
    hmv_encoders_t e;
    hmv_frame_t *r = request(b, hmv_encode_get_encoders(b, sizeof b, 3));
    CHECK_EQ(hmv_decode_encoders(r, &e), HMV_ERR_NONE);
    CHECK_EQ(e.left, 7);
    CHECK_EQ(e.right, -3);
    CHECK_EQ(e.timestamp_us, 123456);
    r = request(b, hmv_encode_reset_encoders(b, sizeof b, 4));
    CHECK_EQ(ack_of(r), HMV_MSG_RESET_ENCODERS);
    CHECK_EQ(enc_left.count, 0);

    /* A corrupted frame stops the wheels (no reply), the next valid one is
     * answered. */
    CHECK_EQ(board.left_us, 1600);
    uint8_t n = hmv_encode_set_speed(b, sizeof b, 5, 200, 200);
    b[5] ^= 0x40;
    int before = n_replies;
    send_bytes(b, n);
    CHECK_EQ(n_replies, before);
    CHECK_EQ(board.left_us, 1500);
    CHECK(app.flags & HMV_STATUS_ERROR_STOP);
    r = request(b, hmv_encode_ping(b, sizeof b, 6));
    CHECK_EQ(r->type, HMV_MSG_VERSION);
    /* An unknown type also counts, and is not answered. */
    uint8_t pl[2] = {1, 2};
    request(b, hmv_encode_set_speed(b, sizeof b, 7, 100, 100));
    before = n_replies;
    send_bytes(b, hmv_encode(b, sizeof b, 0x33, 8, pl, 2));
    CHECK_EQ(n_replies, before);
    CHECK_EQ(board.left_us, 1500);
    /* Truncated frame then silence: dropped after the inter-byte timeout. */
    n = hmv_encode_ping(b, sizeof b, 9);
    send_bytes(b, 4);
    advance(MS(HMV_INTERBYTE_DEFAULT_MS) - 1);
    CHECK_EQ(hmv_parser_pending(&link_.parser), 4);
    advance(1);
    CHECK_EQ(hmv_parser_pending(&link_.parser), 0);
    hmv_status_t st;
    r = request(b, hmv_encode_get_status(b, sizeof b, 10));
    CHECK_EQ(hmv_decode_status(r, &st), HMV_ERR_NONE);
    CHECK_EQ(st.frames_bad, 2); /* CRC + truncated */
    CHECK_EQ(st.frames_unknown, 1);
}

/* A gap just under the inter-byte timeout keeps the frame, just over drops it;
 * the timeout is set in ms through SET_INTERBYTE and measured in time. */
static void test_interbyte_timeout(void)
{
    uint8_t b[32];
    for (int ms = 1; ms <= 20; ms += 19) {
        reset();
        if (ms != HMV_INTERBYTE_DEFAULT_MS) {
            hmv_frame_t *r = request(b, hmv_encode_set_interbyte(b, sizeof b, 1, (uint16_t)ms));
            CHECK_EQ(ack_of(r), HMV_MSG_SET_INTERBYTE);
        }
        for (int over = 0; over < 2; over++) {
            uint8_t n = hmv_encode_ping(b, sizeof b, (uint8_t)(10 + over));
            int before = n_replies;
            send_bytes(b, 3);
            advance(MS(ms) + (over ? 1u : -1u)); /* the gap, in ticks */
            send_bytes(b + 3, (uint8_t)(n - 3));
            CHECK_EQ(n_replies, before + (over ? 0 : 1));
            advance(MS(ms) + 1);
        }
    }
    /* Out of range: refused. */
    reset();
    hmv_frame_t *r = request(b, hmv_encode_set_interbyte(b, sizeof b, 1, 0));
    CHECK_EQ(r->type, HMV_MSG_ERROR);
    r = request(b, hmv_encode_set_interbyte(b, sizeof b, 2, HMV_INTERBYTE_MAX_MS + 1));
    CHECK_EQ(r->type, HMV_MSG_ERROR);
}

/* A retried request (same SEQ, TYPE, payload) is answered from the last reply
 * and not executed again; a new SEQ executes; a stop in between voids the cache. */
static void test_retry_executes_once(void)
{
    uint8_t b[32];
    reset();
    uint8_t n = hmv_encode_reset_encoders(b, sizeof b, 9);
    hmv_frame_t *r = request(b, n);
    CHECK_EQ(ack_of(r), HMV_MSG_RESET_ENCODERS);
    CHECK_EQ(board.resets_calls, 1);
    advance(MS(50));
    r = request(b, n); /* the host's retry */
    CHECK_EQ(ack_of(r), HMV_MSG_RESET_ENCODERS);
    CHECK_EQ(r->seq, 9);
    CHECK_EQ(board.resets_calls, 1);
    CHECK_EQ(app.retries, 1);
    advance(MS(HMV_RETRY_WINDOW_MS) + 1); /* too late to be a retry */
    request(b, n);
    CHECK_EQ(board.resets_calls, 2);
    request(b, hmv_encode_reset_encoders(b, sizeof b, 10));
    CHECK_EQ(board.resets_calls, 3);
    /* A retried SET_SPEED after the timeout stopped the wheels runs them again. */
    request(b, hmv_encode_servo_power(b, sizeof b, 11, 1));
    request(b, hmv_encode_set_timeout(b, sizeof b, 12, 20));
    n = hmv_encode_set_speed(b, sizeof b, 13, 100, 100);
    request(b, n);
    advance(MS(30));
    CHECK_EQ(board.left_us, 1500);
    request(b, n);
    CHECK_EQ(board.left_us, 1600);
    hmv_status_t st;
    r = request(b, hmv_encode_get_status(b, sizeof b, 14));
    CHECK_EQ(hmv_decode_status(r, &st), HMV_ERR_NONE);
    CHECK_EQ(st.retries, 1);
    CHECK_EQ(st.boot_id, 0x1234);
}

/* The command timeout against a 20 ms servo frame at many phases: each wheel's
 * first pulse at or after the deadline is neutral, every pulse before it
 * drives. The board model latches the width at each pulse start. */
static void test_timeout_exact_at_every_phase(void)
{
    static const uint16_t periods[] = {20, 21, 100, 500};
    uint8_t b[32];
    for (unsigned pi = 0; pi < sizeof periods / sizeof periods[0]; pi++) {
        for (uint32_t phase = 0; phase < MS(20); phase += MS(20) / 16 + 7) {
            reset();
            board.frame_len = MS(20);
            board.phase[0] = 0;
            board.phase[1] = MS(10);
            request(b, hmv_encode_servo_power(b, sizeof b, 1, 1));
            request(b, hmv_encode_set_timeout(b, sizeof b, 2, periods[pi]));
            board.now = MS(1000) + phase;
            uint32_t t_cmd = board.now;
            request(b, hmv_encode_set_speed(b, sizeof b, 3, 200, 200));
            uint32_t deadline = t_cmd + MS(periods[pi]);
            /* step 50 us; at each pulse start record the width it takes */
            int driving[2] = {0, 0};
            uint32_t first_neutral[2] = {0, 0};
            uint16_t width[2];
            for (uint32_t t = t_cmd + 1; t < deadline + MS(45); t += 150) {
                uint32_t prev = board.now;
                board.now = t;
                for (int w = 0; w < 2; w++) {
                    uint32_t start = board_next_pulse((uint8_t)w) - board.frame_len; /* last start <= now */
                    if ((int32_t)(start - prev) > 0) {                               /* a pulse began */
                        width[w] = w ? board.right_us : board.left_us;
                        if (width[w] != 1500) {
                            CHECK((int32_t)(start - deadline) < 0); /* never a driving pulse at/after */
                            driving[w]++;
                        } else if (!first_neutral[w]) {
                            first_neutral[w] = start;
                        }
                    }
                }
                app_poll(); /* the main loop's pass, after the pulse latched */
            }
            for (int w = 0; w < 2; w++) {
                CHECK(first_neutral[w] != 0);
                CHECK((int32_t)(first_neutral[w] - deadline) >= 0);
                CHECK((int32_t)(first_neutral[w] - deadline) < (int32_t)MS(20));
                if (periods[pi] > 20) CHECK(driving[w] >= 1);
            }
        }
    }
}

int main(void)
{
    RUN(test_ping);
    RUN(test_speed_power_and_errors);
    RUN(test_timeout_stop);
    RUN(test_encoders_and_link_errors);
    RUN(test_interbyte_timeout);
    RUN(test_retry_executes_once);
    RUN(test_timeout_exact_at_every_phase);
    return check_summary("test_app");
}
