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
void board_reset_encoders(void)
{
    enc_reset(&enc_left);
    enc_reset(&enc_right);
}
uint8_t board_usb_configured(void) { return board.usb_configured; }
#endif
