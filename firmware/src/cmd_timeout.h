/* cmd_timeout.h - command timeout state machine, hardware independent.
 *
 *   DISARMED --kick--> ARMED --(no kick for period_ms)--> EXPIRED
 *   any state --kick--> ARMED (elapsed restarts); --disarm--> DISARMED
 * cmdto_tick() returns 1 exactly once, on the ARMED -> EXPIRED transition. */
#ifndef HMV_CMD_TIMEOUT_H
#define HMV_CMD_TIMEOUT_H

#include <stdint.h>

#define CMDTO_DISARMED 0u
#define CMDTO_ARMED    1u
#define CMDTO_EXPIRED  2u

typedef struct {
    uint16_t period_ms;  /* [ms] */
    uint16_t elapsed_ms; /* [ms] since the last kick (saturates) */
    uint8_t state;
} cmdto_t;

void cmdto_init(cmdto_t *t, uint16_t period_ms);
/* Change the period; an armed timer restarts its count. */
void cmdto_set_period(cmdto_t *t, uint16_t period_ms);
/* A valid motion command arrived. */
void cmdto_kick(cmdto_t *t);
/* Motion was stopped on purpose: nothing to time out. */
void cmdto_disarm(cmdto_t *t);
/* Advance by dt_ms; 1 if the timeout expired during this step. */
uint8_t cmdto_tick(cmdto_t *t, uint16_t dt_ms);

#endif
