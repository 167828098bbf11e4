/* test_servo_encoder_timeout.c - servo timing maths and the compare-event
 * scheduler, encoder counting, command timeout state machine. */
#include <stdint.h>
#include "check.h"
#include "cmd_timeout.h"
#include "fw_config.h"
#include "encoder.h"
#include "servo.h"

static void test_pulse_mapping(void)
{
    CHECK_EQ(servo_pulse_us(0, 0), 1500);
    CHECK_EQ(servo_pulse_us(0, 1), 1500);
    CHECK_EQ(servo_pulse_us(500, 0), 2000);
    CHECK_EQ(servo_pulse_us(-500, 0), 1000);
    CHECK_EQ(servo_pulse_us(500, 1), 1000);
    CHECK_EQ(servo_pulse_us(-1, 1), 1501);
    CHECK_EQ(servo_pulse_us(137, 0), 1637);
    CHECK_EQ(servo_pulse_us(9999, 0), 2000);   /* clamped */
    CHECK_EQ(servo_pulse_us(-32768, 0), 1000); /* clamped */
    CHECK_EQ(servo_us_to_ticks(1500), 4500);
    CHECK_EQ(servo_us_to_ticks(2000), 6000);
    CHECK_EQ(servo_ticks_to_us(4501), 1500);
    CHECK_EQ(servo_ticks_to_us(4502), 1501);
    /* 1 us resolution: every command step moves the pulse by 3 ticks. */
    for (int s = -500; s < 500; s++) {
        uint16_t a = servo_us_to_ticks(servo_pulse_us((int16_t)s, 0));
        uint16_t b = servo_us_to_ticks(servo_pulse_us((int16_t)(s + 1), 0));
        if (b - a != 3) {
            CHECK(0);
            return;
        }
    }
    CHECK(1);
}

/* Drive a channel as the compare interrupt does, on an ideal 16-bit timer,
 * and record the edges (absolute time in ticks, 32-bit). */
typedef struct {
    uint32_t t[64];
    int level[64];
    int n;
} edges_t;

static void run_channel(servo_chan_t *ch, uint16_t first, int events, edges_t *e, int change_at,
                        uint16_t new_width)
{
    uint32_t abs_time = first; /* absolute time of the pending compare */
    uint16_t cmp = first;
    e->n = 0;
    for (int i = 0; i < events; i++) {
        if (i == change_at) servo_chan_set(ch, new_width);
        int level = SERVO_NEXT_LEVEL(*ch);
        uint16_t next = 0;
        SERVO_EVENT(*ch, cmp, next);
        CHECK_EQ(level, ch->high);
        if (e->n < 64) {
            e->t[e->n] = abs_time;
            e->level[e->n] = level;
            e->n++;
        }
        abs_time += (uint16_t)(next - cmp); /* the timer wraps modulo 2^16 */
        cmp = next;
    }
}

static void test_scheduler_widths_and_period(void)
{
    servo_chan_t ch;
    edges_t e;
    servo_chan_init(&ch, 65000u, servo_us_to_ticks(1500)); /* start near the wrap */
    ch.enabled = 1;
    run_channel(&ch, 65000u, 20, &e, 8, servo_us_to_ticks(1873));
    /* Edges alternate high/low; high at even events. */
    for (int i = 0; i < e.n; i++) CHECK_EQ(e.level[i], (i % 2) == 0);
    for (int i = 0; i + 2 < e.n; i += 2) {
        uint32_t width = e.t[i + 1] - e.t[i];
        uint32_t period = e.t[i + 2] - e.t[i];
        CHECK_EQ(period, SERVO_FRAME_TICKS);
        /* The new width is taken at the first frame start after the change. */
        CHECK_EQ(width, i < 8 ? 4500 : 5619);
    }
}

static void test_scheduler_disabled_and_busy(void)
{
    servo_chan_t ch;
    edges_t e;
    servo_chan_init(&ch, 100u, servo_us_to_ticks(1500));
    ch.enabled = 0;
    run_channel(&ch, 100u, 5, &e, -1, 0);
    for (int i = 0; i < e.n; i++) CHECK_EQ(e.level[i], 0);
    for (int i = 0; i + 1 < e.n; i++) CHECK_EQ(e.t[i + 1] - e.t[i], SERVO_FRAME_TICKS);

    /* While main is writing (cmd_busy), the event keeps the previous width. */
    servo_chan_init(&ch, 100u, 3000);
    ch.enabled = 1;
    ch.cmd_busy = 1;
    ch.width_cmd = 0x1234; /* torn value in the middle of a write */
    uint16_t next = 0;
    SERVO_EVENT(ch, 100u, next);
    CHECK_EQ(next, 3100);
    CHECK_EQ(ch.width, 3000);
}

static void test_encoder(void)
{
    enc_chan_t e;
    enc_init(&e);
    for (int i = 0; i < 10; i++) ENC_PULSE(e);
    CHECK_EQ(e.count, 10);
    enc_set_direction(&e, -20);
    for (int i = 0; i < 25; i++) ENC_PULSE(e);
    CHECK_EQ(e.count, -15);
    enc_set_direction(&e, 0); /* stop: keep counting the way it turned */
    ENC_PULSE(e);
    CHECK_EQ(e.count, -16);
    enc_set_direction(&e, 1);
    ENC_PULSE(e);
    CHECK_EQ(e.count, -15);
    enc_reset(&e);
    CHECK_EQ(e.count, 0);
    /* 32-bit range */
    e.count = 2147483646;
    ENC_PULSE(e);
    CHECK_EQ(e.count, 2147483647);
}

#define MS(x) ((uint32_t)(x) * FW_TICKS_PER_MS)
static void test_timeout(void)
{
    cmdto_t t;
    uint32_t now = 0xFFFF0000u; /* near the clock's wrap */
    cmdto_init(&t, 100);
    CHECK_EQ(t.state, CMDTO_DISARMED);
    CHECK_EQ(cmdto_expired(&t, now + MS(1000)), 0); /* nothing to time out */
    cmdto_kick(&t, now);
    CHECK_EQ(cmdto_expired(&t, now + MS(60)), 0);
    CHECK_EQ(cmdto_expired(&t, now + MS(100) - 1), 0); /* one tick before */
    CHECK_EQ(cmdto_due(&t, now + MS(100)), 1);
    CHECK_EQ(cmdto_expired(&t, now + MS(100)), 1); /* exactly at 100 ms, across the wrap */
    CHECK_EQ(t.state, CMDTO_EXPIRED);
    CHECK_EQ(cmdto_expired(&t, now + MS(120)), 0); /* reported once */
    cmdto_kick(&t, now);
    cmdto_kick(&t, now + MS(80)); /* a new command restarts the count */
    CHECK_EQ(cmdto_expired(&t, now + MS(179)), 0);
    CHECK_EQ(cmdto_expired(&t, now + MS(180)), 1);
    cmdto_kick(&t, now);
    cmdto_disarm(&t);
    CHECK_EQ(cmdto_expired(&t, now + MS(500)), 0);
    /* A new period counts from the last command. */
    cmdto_kick(&t, now);
    cmdto_set_period(&t, 60000);
    CHECK_EQ(t.period_ms, 60000);
    CHECK_EQ(cmdto_expired(&t, now + MS(59999)), 0);
    CHECK_EQ(cmdto_expired(&t, now + MS(60000)), 1);
    cmdto_set_period(&t, 65535);
    cmdto_kick(&t, now);
    CHECK_EQ(cmdto_expired(&t, now + MS(65534)), 0);
    CHECK_EQ(cmdto_expired(&t, now + MS(65535)), 1);
}

int main(void)
{
    RUN(test_pulse_mapping);
    RUN(test_scheduler_widths_and_period);
    RUN(test_scheduler_disabled_and_busy);
    RUN(test_encoder);
    RUN(test_timeout);
    return check_summary("test_servo_encoder_timeout");
}
