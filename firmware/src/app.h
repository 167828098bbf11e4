/* app.h - request handling of the robot base, hardware independent.
 *
 * Owns the wheel speeds in force, the servo power state, the command timeout
 * and the error-stop policy; talks to the hardware only through board.h. Each
 * transport (USB CDC, EUSART, the simulator's pty) is an app_link_t with its
 * own parser; replies go back on the link the request came from. (Replies
 * are sent through a plain function, board_link_send(): on SDCC pic16 a call
 * through a function pointer masks all interrupts for a few cycles, which
 * would jitter the servo pulse edges.) */
#ifndef HMV_APP_H
#define HMV_APP_H

#include <stdint.h>
#include "hmv_protocol.h"
#include "cmd_timeout.h"

typedef struct {
    hmv_parser_t parser;
    uint8_t id;                 /* passed to board_link_send() */
    hmv_counter_t bad_seen;     /* parser error total at the last check */
    hmv_counter_t unknown_seen; /* parser unknown-type count at the last check */
    uint16_t idle_ms;           /* [ms] since the last received byte */
} app_link_t;

typedef struct {
    int16_t speed_left;  /* [us offset] in force */
    int16_t speed_right; /* [us offset] */
    uint8_t servo_power;
    uint8_t flags; /* HMV_STATUS_TIMED_OUT / HMV_STATUS_ERROR_STOP */
    uint8_t reset_cause;
    uint8_t transports;
    uint16_t timeouts;
    cmdto_t timeout;
} app_state_t;

extern app_state_t app;

/* Reset state: wheels stopped, servo power off, default timeout. */
void app_init(uint8_t reset_cause, uint8_t transports);
void app_link_init(app_link_t *l, uint8_t id);
/* Feed one received byte; complete requests are answered through
 * board_link_send(l->id, ...). */
void app_link_rx(app_link_t *l, uint8_t byte);
/* Advance a link's idle timer; after HMV_INTERBYTE_TIMEOUT_MS of silence a
 * partial frame is discarded (and any complete frame behind it answered). */
void app_link_tick(app_link_t *l, uint16_t dt_ms);
/* Advance the command timeout by dt_ms. */
void app_tick(uint16_t dt_ms);
/* Answer one request into reply (cap bytes); returns the reply length. */
uint8_t app_handle(app_link_t *l, const hmv_frame_t *req, uint8_t *reply, uint8_t cap);
/* Stop both wheels; reason is HMV_STATUS_TIMED_OUT, HMV_STATUS_ERROR_STOP or 0. */
void app_stop(uint8_t reason);

#endif
