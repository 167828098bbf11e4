/* cmd_timeout.c - command timeout state machine (see cmd_timeout.h). */
#include "cmd_timeout.h"
#include "fw_config.h"

void cmdto_init(cmdto_t *t, uint16_t period_ms)
{
    t->state = CMDTO_DISARMED;
    t->deadline = 0;
    cmdto_set_period(t, period_ms);
}

void cmdto_set_period(cmdto_t *t, uint16_t period_ms)
{
    uint32_t kick = t->deadline - t->period_ticks;
    t->period_ms = period_ms;
    t->period_ticks = (uint32_t)period_ms * FW_TICKS_PER_MS;
    t->deadline = kick + t->period_ticks;
}

void cmdto_kick(cmdto_t *t, uint32_t now)
{
    t->deadline = now + t->period_ticks;
    t->state = CMDTO_ARMED;
}

void cmdto_disarm(cmdto_t *t) { t->state = CMDTO_DISARMED; }

uint8_t cmdto_due(const cmdto_t *t, uint32_t at)
{
    return (uint8_t)(t->state == CMDTO_ARMED && (int32_t)(at - t->deadline) >= 0);
}

uint8_t cmdto_expired(cmdto_t *t, uint32_t now)
{
    if (!cmdto_due(t, now)) { return 0; }
    t->state = CMDTO_EXPIRED;
    return 1;
}
