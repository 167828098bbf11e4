/* fuzz_parser.c - libFuzzer target: arbitrary bytes into the frame parser
 * and into the complete request handler (app link with a fake board).
 *
 * The first input byte picks how often the link goes idle (flush). Checks,
 * besides the sanitizers: the parser never holds more than one frame, every
 * delivered frame is well formed and re-encodes to a frame the parser gives
 * back unchanged, every reply of the request handler is a valid frame, and a
 * parser whose next() calls are skipped while HMV_PARSER_DUE is false (as the
 * firmware's receive path does) delivers the same frames with the same
 * counters after every byte. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "app.h"
#include "board.h"
#include "encoder.h"
#include "hmv_protocol.h"

void board_servo_power(uint8_t on) { (void)on; }
void board_set_pulses_us(uint16_t l, uint16_t r)
{
    if (l < 1000 || l > 2000 || r < 1000 || r > 2000) abort();
}
void board_read_encoders(hmv_encoders_t *out)
{
    out->left = enc_left.count;
    out->right = enc_right.count;
    out->timestamp_us = 0;
}
void board_reset_encoders(void) {}
uint8_t board_usb_configured(void) { return 0; }
static uint32_t now_ticks;
uint32_t board_now(void) { return now_ticks; }
uint32_t board_next_pulse(uint8_t wheel) { return now_ticks + (wheel ? 30000u : 0u); }
uint8_t board_pulse_epoch(void) { return (uint8_t)(now_ticks / 30000u); }
uint16_t board_rx_overflows(uint8_t link)
{
    (void)link;
    return 0;
}
uint16_t board_boot_id(void) { return 7; }

static hmv_parser_t reply_parser;
void board_link_send(uint8_t id, const uint8_t HMV_NEAR *d, uint8_t n)
{
    (void)id;
    hmv_frame_t f;
    if (n < HMV_MIN_FRAME || n > HMV_MAX_FRAME) abort();
    for (uint8_t i = 0; i < n; i++) hmv_parser_push(&reply_parser, d[i]);
    if (!hmv_parser_next(&reply_parser, &f)) abort(); /* a reply is one valid frame */
    if (f.type < 0x80) abort();
    if (hmv_parser_pending(&reply_parser) != 0) abort();
}

static void check_frame(const hmv_frame_t *f)
{
    uint8_t buf[HMV_MAX_FRAME];
    hmv_parser_t q;
    hmv_frame_t g;
    if (f->len > HMV_MAX_PAYLOAD || !hmv_type_known(f->type)) abort();
    uint8_t n = hmv_encode(buf, sizeof buf, f->type, f->seq, f->payload, f->len);
    if (n != HMV_FRAME_SIZE(f->len)) abort();
    hmv_parser_init(&q);
    for (uint8_t i = 0; i < n; i++) hmv_parser_push(&q, buf[i]);
    if (!hmv_parser_next(&q, &g)) abort();
    if (g.type != f->type || g.seq != f->seq || g.len != f->len || memcmp(g.payload, f->payload, f->len))
        abort();
}

static void same_parsers(const hmv_parser_t *a, const hmv_parser_t *b)
{
    if (memcmp(&a->stats, &b->stats, sizeof a->stats) != 0 || a->count != b->count || a->drops != b->drops)
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    hmv_parser_t p;
    hmv_parser_t gated;
    hmv_frame_t f;
    hmv_frame_t fg;
    app_link_t link;
    if (size == 0) return 0;
    uint8_t idle_every = data[0];
    data++;
    size--;

    hmv_parser_init(&p);
    hmv_parser_init(&gated);
    hmv_parser_init(&reply_parser);
    app_init(0, HMV_TRANSPORT_UART);
    app_link_init(&link, 0);
    for (size_t i = 0; i < size; i++) {
        hmv_parser_push(&p, data[i]);
        hmv_parser_push(&gated, data[i]);
        if (HMV_PARSER_DUE(&gated)) {
            while (hmv_parser_next(&p, &f)) {
                check_frame(&f);
                if (!hmv_parser_next(&gated, &fg) || fg.type != f.type || fg.seq != f.seq || fg.len != f.len ||
                    memcmp(fg.payload, f.payload, f.len) != 0)
                    abort();
            }
            if (hmv_parser_next(&gated, &fg)) abort();
        } else if (hmv_parser_next(&p, &f)) {
            abort(); /* a frame the gated parser would not have looked for */
        }
        same_parsers(&p, &gated);
        if (hmv_parser_pending(&p) > HMV_MAX_FRAME) abort();
        now_ticks += 260u; /* one byte at 115200 baud */
        app_link_heard(&link, now_ticks);
        app_link_rx(&link, data[i]);
        app_poll();
        if (idle_every && (i % idle_every) == 0) {
            while (hmv_parser_flush(&p, &f)) check_frame(&f);
            while (hmv_parser_flush(&gated, &fg)) {}
            same_parsers(&p, &gated);
            if (hmv_parser_pending(&p) != 0) abort();
            now_ticks += app.interbyte_ticks + 1u; /* the timeout in force: a SET_INTERBYTE in the input may have changed it */
            app_link_idle(&link);
            if (hmv_parser_pending(&link.parser) != 0) abort();
            now_ticks += 20u * 3000u;
            app_poll();
        }
    }
    while (hmv_parser_flush(&p, &f)) check_frame(&f);
    return 0;
}
