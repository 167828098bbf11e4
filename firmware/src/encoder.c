/* encoder.c - single-channel wheel encoder counting (see encoder.h). */
#include "encoder.h"

enc_chan_t enc_left;
enc_chan_t enc_right;

void enc_init(enc_chan_t *e)
{
    e->count = 0;
    e->dir = 1;
}

void enc_set_direction(enc_chan_t *e, int16_t speed) { ENC_SET_DIRECTION(*e, speed); }

void enc_reset(enc_chan_t *e) { e->count = 0; }
