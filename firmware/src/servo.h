/* servo.h - RC servo pulse timing, hardware independent.
 *
 * Each channel produces one pulse per 20 ms frame. The timing runs on
 * compare events of a free-running 16-bit timer (3 ticks per us): at a
 * frame-start event the pin goes high (if the channel is enabled) and the
 * next event is scheduled width ticks later; at the pulse-end event the pin
 * goes low and the next frame start is scheduled SERVO_FRAME_TICKS after the
 * previous one, so the period never drifts whatever the interrupt latency.
 */
#ifndef HMV_SERVO_H
#define HMV_SERVO_H

#include <stdint.h>
#include "fw_config.h"

typedef struct {
    uint16_t rise;               /* [tick] compare time of this frame's start  */
    uint16_t width;              /* [tick] width of the pulse in progress      */
    volatile uint16_t width_cmd; /* [tick] width for the next frames (main)    */
    volatile uint8_t cmd_busy;   /* main is writing width_cmd: do not latch it */
    volatile uint8_t enabled;    /* 0: keep the pin low (servo unpowered)      */
    uint8_t high;                /* pin level set by the last event            */
} servo_chan_t;

/* Pulse width [us] for a speed command [us offset from neutral], clamped to
 * SERVO_MIN_US..SERVO_MAX_US; reversed mirrors the direction. */
uint16_t servo_pulse_us(int16_t speed, uint8_t reversed);
/* Timer ticks for a pulse width [us]. */
uint16_t servo_us_to_ticks(uint16_t us);
/* Pulse width [us] for a tick count (rounded to nearest). */
uint16_t servo_ticks_to_us(uint16_t ticks);

/* Initialise a channel whose first frame starts at compare time first_rise. */
void servo_chan_init(servo_chan_t *ch, uint16_t first_rise, uint16_t width_ticks);
/* Set the pulse width of the following frames (called from main context;
 * safe against the event interrupt, which keeps the old width if it fires
 * while the two bytes are being written). */
void servo_chan_set(servo_chan_t *ch, uint16_t width_ticks);

/* Process one compare event of channel ch (lvalue) that fired at compare time
 * now. Afterwards ch.high is the pin level to drive and next the compare time
 * of the following event. Expands to plain statements, no calls, so that the
 * interrupt routine stays call-free. The caller drives the pin from ch.high
 * BEFORE expanding this, for the shortest and constant latency:
 *     pin = ch.enabled && !ch.high;  SERVO_EVENT(ch, now, next);          */
#define SERVO_EVENT(ch, now, next)                                                                           \
    do {                                                                                                     \
        if ((ch).high) {                                                                                     \
            (ch).high = 0;                                                                                   \
            (next) = (uint16_t)((ch).rise + SERVO_FRAME_TICKS);                                              \
        } else {                                                                                             \
            (ch).rise = (now);                                                                               \
            if (!(ch).cmd_busy) { (ch).width = (ch).width_cmd; }                                             \
            if ((ch).enabled) {                                                                              \
                (ch).high = 1;                                                                               \
                (next) = (uint16_t)((now) + (ch).width);                                                     \
            } else {                                                                                         \
                (next) = (uint16_t)((now) + SERVO_FRAME_TICKS);                                              \
            }                                                                                                \
        }                                                                                                    \
    } while (0)

/* Level the pin must take at the event about to be processed. */
/* servo_chan_set() and servo_us_to_ticks() as statement / expression macros
 * on a channel variable (no call, no pointer, no multiplication). */
#define SERVO_CHAN_SET(ch, width_ticks)                                                                      \
    do {                                                                                                     \
        (ch).cmd_busy = 1;                                                                                   \
        (ch).width_cmd = (width_ticks);                                                                      \
        (ch).cmd_busy = 0;                                                                                   \
    } while (0)
#if SERVO_TICKS_PER_US != 3
#error "SERVO_US_TO_TICKS assumes 3 ticks per us"
#endif
#define SERVO_US_TO_TICKS(us) ((uint16_t)((uint16_t)((us) << 1) + (us)))

#define SERVO_NEXT_LEVEL(ch) ((uint8_t)(!(ch).high && (ch).enabled))

#endif
