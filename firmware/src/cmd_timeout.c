/* cmd_timeout.c - command timeout state machine (see cmd_timeout.h). */
#include "cmd_timeout.h"

void cmdto_init(cmdto_t *t, uint16_t period_ms)
{
    t->period_ms = period_ms;
    t->elapsed_ms = 0;
    t->state = CMDTO_DISARMED;
}

void cmdto_set_period(cmdto_t *t, uint16_t period_ms)
{
    t->period_ms = period_ms;
    t->elapsed_ms = 0;
}

void cmdto_kick(cmdto_t *t)
{
    t->elapsed_ms = 0;
    t->state = CMDTO_ARMED;
}

void cmdto_disarm(cmdto_t *t)
{
    t->elapsed_ms = 0;
    t->state = CMDTO_DISARMED;
}

uint8_t cmdto_tick(cmdto_t *t, uint16_t dt_ms)
{
    uint16_t room;
    if (t->state != CMDTO_ARMED) { return 0; }
    room = (uint16_t)(0xFFFFu - t->elapsed_ms);
    if (room < dt_ms) {
        t->elapsed_ms = 0xFFFFu;
    } else {
        t->elapsed_ms = (uint16_t)(t->elapsed_ms + dt_ms);
    }
    if (t->elapsed_ms >= t->period_ms) {
        t->state = CMDTO_EXPIRED;
        return 1;
    }
    return 0;
}
