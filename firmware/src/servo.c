/* servo.c - RC servo pulse timing maths (see servo.h). */
#include "servo.h"

uint16_t servo_pulse_us(int16_t speed, uint8_t reversed)
{
    int16_t s = speed;
    if (s > (int16_t)(SERVO_MAX_US - SERVO_NEUTRAL_US)) {
        s = (int16_t)(SERVO_MAX_US - SERVO_NEUTRAL_US);
    } else if (s < -(int16_t)(SERVO_NEUTRAL_US - SERVO_MIN_US)) {
        s = -(int16_t)(SERVO_NEUTRAL_US - SERVO_MIN_US);
    }
    if (reversed) { s = (int16_t)-s; }
    return (uint16_t)((int16_t)SERVO_NEUTRAL_US + s);
}

uint16_t servo_us_to_ticks(uint16_t us) { return SERVO_US_TO_TICKS(us); }

uint16_t servo_ticks_to_us(uint16_t ticks)
{
    return (uint16_t)((ticks + SERVO_TICKS_PER_US / 2u) / SERVO_TICKS_PER_US);
}

void servo_chan_init(servo_chan_t *ch, uint16_t first_rise, uint16_t width_ticks)
{
    ch->rise = (uint16_t)(first_rise - SERVO_FRAME_TICKS);
    ch->width = width_ticks;
    ch->width_cmd = width_ticks;
    ch->cmd_busy = 0;
    ch->enabled = 0;
    ch->high = 0;
}

void servo_chan_set(servo_chan_t *ch, uint16_t width_ticks) { SERVO_CHAN_SET(*ch, width_ticks); }
