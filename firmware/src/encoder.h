/* encoder.h - single-channel wheel encoder counting, hardware independent.
 *
 * A single-channel (hall switch) encoder gives pulses but no direction; the
 * direction is taken from the speed commanded to that wheel: positive
 * command -> count up, negative -> count down, zero -> keep the last
 * direction (the wheel may still be coasting after a stop command). */
#ifndef HMV_ENCODER_H
#define HMV_ENCODER_H

#include <stdint.h>

typedef struct {
    volatile int32_t count; /* [pulses] */
    volatile int8_t dir;    /* +1 or -1 */
} enc_chan_t;

extern enc_chan_t enc_left;
extern enc_chan_t enc_right;

void enc_init(enc_chan_t *e);
/* Take the counting direction from a speed command. */
void enc_set_direction(enc_chan_t *e, int16_t speed);
/* Called from main context with the pulse interrupt masked. */
void enc_reset(enc_chan_t *e);

/* The counting direction from a speed command, on a channel variable (no
 * call, no pointer: the firmware's receive path uses it per SET_SPEED). */
#define ENC_SET_DIRECTION(e, speed)                                                                          \
    do {                                                                                                     \
        if ((speed) > 0) {                                                                                   \
            (e).dir = 1;                                                                                     \
        } else if ((speed) < 0) {                                                                            \
            (e).dir = -1;                                                                                    \
        }                                                                                                    \
    } while (0)

/* One encoder pulse; statement macro for the interrupt routine (no call). */
#define ENC_PULSE(e)                                                                                         \
    do {                                                                                                     \
        if ((e).dir < 0) {                                                                                   \
            (e).count--;                                                                                     \
        } else {                                                                                             \
            (e).count++;                                                                                     \
        }                                                                                                    \
    } while (0)

#endif
