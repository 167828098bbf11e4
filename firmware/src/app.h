/* app.h - request handling of the robot base, hardware independent.
 *
 * Owns the wheel speeds in force, the servo power state, the command timeout,
 * the inter-byte timeout, the retry cache and the error-stop policy; talks to
 * the hardware only through board.h. Each transport (USB CDC, EUSART, the
 * simulator's pty) is an app_link_t with its own parser; replies go back on
 * the link the request came from. (Replies are sent through a plain function,
 * board_link_send(): on SDCC pic16 a call through a function pointer masks all
 * interrupts for a few cycles, which would jitter the servo pulse edges.)
 *
 * Times are board_now() ticks (FW_TICKS_PER_MS per ms). The board's main loop
 * calls, in any order and as often as it gets round:
 *     app_link_rx(link, byte)         for each received byte
 *     app_link_heard(link, t_rx)      with the arrival time of the newest byte received
 *     app_link_idle(link)             to drop a partial frame after the inter-byte timeout
 *     app_poll()                      the command timeout
 * Each call does a bounded amount of work; app_link_rx does almost none for a
 * byte that does not complete a candidate frame. */
#ifndef HMV_APP_H
#define HMV_APP_H

#include <stdint.h>
#include "hmv_protocol.h"
#include "cmd_timeout.h"

#define APP_MAX_REQUEST_PAYLOAD 4u /* longest request payload (SET_SPEED) */

typedef struct {
    hmv_parser_t parser;
    uint8_t id;                 /* passed to board_link_send() */
    uint8_t drops_seen;         /* parser.drops at the last check */
    uint32_t last_rx;           /* [tick] arrival of the last received byte */
    /* Retry cache: the last request and its reply. */
    uint8_t last_valid;
    uint8_t last_epoch; /* app.stop_epoch when cached */
    uint8_t last_type, last_seq, last_len;
    uint8_t last_payload[APP_MAX_REQUEST_PAYLOAD];
    uint32_t last_time; /* [tick] when the last request was answered */
    uint8_t last_reply_len;
    uint8_t last_reply[HMV_MAX_FRAME];
} app_link_t;

typedef struct {
    int16_t speed_left;  /* [us offset] in force */
    int16_t speed_right; /* [us offset] */
    uint8_t servo_power;
    uint8_t flags; /* HMV_STATUS_TIMED_OUT / HMV_STATUS_ERROR_STOP */
    uint8_t reset_cause;
    uint8_t transports;
    uint8_t neutral_latched; /* bit 0 left, bit 1 right: neutral set ahead of the deadline */
    uint8_t stop_epoch;      /* counts stops; a stop invalidates the retry caches */
    uint8_t poll_epoch;      /* board_pulse_epoch() when app_poll() last looked */
    uint8_t poll_due;        /* the deadline moved: app_poll() looks at once */
    uint16_t timeouts;
    uint16_t retries;
    uint16_t interbyte_ms;    /* [ms] */
    uint32_t interbyte_ticks; /* [tick] */
    cmdto_t timeout;
} app_state_t;

extern app_state_t app;

/* Reset state: wheels stopped, servo power off, default timeouts. */
void app_init(uint8_t reset_cause, uint8_t transports);
void app_link_init(app_link_t HMV_NEAR *l, uint8_t id);
/* Feed one received byte; complete requests are answered through
 * board_link_send(l->id, ...). */
void app_link_rx(app_link_t HMV_NEAR *l, uint8_t byte);
/* The newest byte received on this link (fed or still queued) arrived at t_rx
 * [tick]: the inter-byte timeout counts from there. */
#define app_link_heard(l, t_rx) ((l)->last_rx = (t_rx))
/* Call when no received byte of this link is waiting: after the inter-byte
 * timeout of silence a partial frame is discarded (and any complete frame
 * behind it answered). */
void app_link_idle(app_link_t HMV_NEAR *l);
/* The command timeout: sets a wheel's pulse to neutral ahead of the deadline
 * when that wheel's next pulse comes at or after it, so that the first neutral
 * pulse is the first one at or after the deadline, and stops the wheels (speeds
 * 0, TIMED_OUT) at the first pulse start after it. It looks only when a pulse
 * started or a command moved the deadline (a few cycles otherwise). */
void app_poll(void);
/* Answer one request into reply (cap bytes); returns the reply length. */
uint8_t app_handle(app_link_t HMV_NEAR *l, const hmv_frame_t HMV_NEAR *req, uint8_t HMV_NEAR *reply, uint8_t cap);
/* Stop both wheels; reason is HMV_STATUS_TIMED_OUT, HMV_STATUS_ERROR_STOP or 0. */
void app_stop(uint8_t reason);

#endif
