/* cmd_timeout.h - command timeout state machine, hardware independent.
 *
 *   DISARMED --kick(now)--> ARMED --(now - kick >= period)--> EXPIRED
 *   any state --kick--> ARMED (the count restarts); --disarm--> DISARMED
 *
 * Time is the board's free-running tick count (board_now(), FW_TICKS_PER_MS
 * per millisecond, wrapping modulo 2^32); differences are taken modulo 2^32,
 * valid for periods below 2^31 ticks (715 s at 3 MHz). The deadline is exact:
 * cmdto_expired() reports it at the first call at or after kick + period,
 * however seldom it is called, and never before. */
#ifndef HMV_CMD_TIMEOUT_H
#define HMV_CMD_TIMEOUT_H

#include <stdint.h>

#define CMDTO_DISARMED 0u
#define CMDTO_ARMED    1u
#define CMDTO_EXPIRED  2u

typedef struct {
    uint16_t period_ms;    /* [ms] */
    uint32_t period_ticks; /* [tick] period_ms * FW_TICKS_PER_MS */
    uint32_t deadline;     /* [tick] kick time + period_ticks, while ARMED */
    uint8_t state;
} cmdto_t;

void cmdto_init(cmdto_t *t, uint16_t period_ms);
/* Change the period; an armed timer keeps its kick time (the new period counts
 * from the last command). */
void cmdto_set_period(cmdto_t *t, uint16_t period_ms);
/* A valid motion command was accepted at time now [tick]. */
void cmdto_kick(cmdto_t *t, uint32_t now);
/* Motion was stopped on purpose: nothing to time out. */
void cmdto_disarm(cmdto_t *t);
/* 1 if armed and t is at or after the deadline (does not change the state). */
uint8_t cmdto_due(const cmdto_t *t, uint32_t at);
/* 1 exactly once: at the first call with now at or after the deadline. */
uint8_t cmdto_expired(cmdto_t *t, uint32_t now);

#endif
