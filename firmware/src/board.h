/* board.h - what the hardware-independent application needs from a board.
 * Implemented by the PIC18F4550 firmware (board_pic18.c) and by the
 * firmware-in-the-loop simulator (firmware/sim). */
#ifndef HMV_BOARD_H
#define HMV_BOARD_H

#include <stdint.h>
#include "hmv_protocol.h"

/* Switch the servo supply (and the servo pulses) on or off. */
void board_servo_power(uint8_t on);
/* Pulse widths [us] for the following frames. */
void board_set_pulses_us(uint16_t left_us, uint16_t right_us);
/* Consistent snapshot of both counters and the time of the snapshot. */
void board_read_encoders(hmv_encoders_t *out);
/* Zero both counters. */
void board_reset_encoders(void);
/* Send a reply on link id (as given to app_link_init). */
void board_link_send(uint8_t link, const uint8_t *data, uint8_t len);
/* 1 when the USB device is configured by a host. */
uint8_t board_usb_configured(void);

#endif
