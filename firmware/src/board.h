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
void board_link_send(uint8_t link, const uint8_t HMV_NEAR *data, uint8_t len);
/* 1 when the USB device is configured by a host. */
uint8_t board_usb_configured(void);
/* The firmware clock [tick, FW_TICKS_PER_MS per ms], free running, modulo 2^32. */
uint32_t board_now(void);
/* Clock time [tick] at which the next pulse of a wheel (0 left, 1 right) takes
 * the width commanded now: a width set before that time is the first one the
 * servo sees at that time, and no earlier pulse has it. */
uint32_t board_next_pulse(uint8_t wheel);
/* A count (mod 256) that changes whenever board_next_pulse() of either wheel
 * may have changed (a pulse started): the command timeout is looked at then. */
uint8_t board_pulse_epoch(void);
/* Received bytes link id lost before the application saw them (mod 2^16). */
uint16_t board_rx_overflows(uint8_t link);
/* This boot's identifier (changes at every reset). */
uint16_t board_boot_id(void);

#endif
