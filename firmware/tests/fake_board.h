/* fake_board.h - board.h for host tests: records what the app commands. */
#ifndef HMV_FAKE_BOARD_H
#define HMV_FAKE_BOARD_H
#include <stdint.h>
#include "board.h"
#include "encoder.h"
typedef struct {
    uint8_t power;
    uint16_t left_us, right_us;
    int pulses_calls;
    uint32_t now_us;
    uint8_t usb_configured;
    uint32_t now;        /* [tick] board_now() */
    uint32_t frame_len;  /* [tick] servo frame; 0: a new width acts at once */
    uint32_t phase[2];   /* [tick] a pulse of each wheel starts at phase + k * frame_len */
    uint16_t boot_id;
    int resets_calls;
} fake_board_t;
static fake_board_t board;
void board_servo_power(uint8_t on) { board.power = on; }
void board_set_pulses_us(uint16_t l, uint16_t r)
{
    board.left_us = l;
    board.right_us = r;
    board.pulses_calls++;
}
void board_read_encoders(hmv_encoders_t *out)
{
    out->left = enc_left.count;
    out->right = enc_right.count;
    out->timestamp_us = board.now_us;
}
uint32_t board_now(void) { return board.now; }
uint32_t board_next_pulse(uint8_t wheel)
{
    uint32_t k;
    if (board.frame_len == 0) return board.now;
    /* first pulse start strictly after now */
    k = (board.now - board.phase[wheel]) / board.frame_len + 1u;
    return board.phase[wheel] + k * board.frame_len;
}
/* Pulse starts of both wheels up to now (every call differs without frames). */
uint8_t board_pulse_epoch(void)
{
    static uint8_t calls;
    if (board.frame_len == 0) return ++calls;
    return (uint8_t)((board.now - board.phase[0]) / board.frame_len + (board.now - board.phase[1]) / board.frame_len);
}
uint16_t board_rx_overflows(uint8_t link)
{
    (void)link;
    return 0;
}
uint16_t board_boot_id(void) { return board.boot_id; }
void board_reset_encoders(void)
{
    board.resets_calls++;
    enc_reset(&enc_left);
    enc_reset(&enc_right);
}
uint8_t board_usb_configured(void) { return board.usb_configured; }
#endif
