/* app.c - request handling of the robot base (see app.h). */
#include "app.h"
#include "board.h"
#include "encoder.h"
#include "fw_config.h"
#include "servo.h"

app_state_t app;

static void apply_speeds(void)
{
    ENC_SET_DIRECTION(enc_left, app.speed_left);
    ENC_SET_DIRECTION(enc_right, app.speed_right);
    app.neutral_latched = 0;
    board_set_pulses_us(servo_pulse_us(app.speed_left, SERVO_LEFT_REVERSED),
                        servo_pulse_us(app.speed_right, SERVO_RIGHT_REVERSED));
}

void app_stop(uint8_t reason)
{
    app.flags |= reason;
    app.stop_epoch++;
    /* Already at rest (zero speeds are always in force as neutral pulses):
     * nothing to apply, which keeps a flood of bad frames cheap. */
    if (app.speed_left == 0 && app.speed_right == 0 && app.timeout.state != CMDTO_ARMED) { return; }
    app.speed_left = 0;
    app.speed_right = 0;
    cmdto_disarm(&app.timeout);
    apply_speeds();
}

static void set_interbyte(uint16_t ms)
{
    app.interbyte_ms = ms;
    app.interbyte_ticks = (uint32_t)ms * FW_TICKS_PER_MS;
}

void app_init(uint8_t reset_cause, uint8_t transports)
{
    app.servo_power = 0;
    app.flags = 0;
    app.reset_cause = reset_cause;
    app.transports = transports;
    app.timeouts = 0;
    app.retries = 0;
    app.stop_epoch = 0;
    app.poll_due = 1;
    set_interbyte(HMV_INTERBYTE_DEFAULT_MS);
    cmdto_init(&app.timeout, HMV_TIMEOUT_DEFAULT_MS);
    enc_init(&enc_left);
    enc_init(&enc_right);
    board_servo_power(0);
    app.speed_left = 0;
    app.speed_right = 0;
    apply_speeds();
}

void app_link_init(app_link_t HMV_NEAR *l, uint8_t id)
{
    hmv_parser_init(&l->parser);
    l->id = id;
    l->drops_seen = 0;
    l->last_rx = 0;
    l->last_valid = 0;
}

static uint8_t error_reply(const hmv_frame_t HMV_NEAR *req, uint8_t code, uint8_t HMV_NEAR *reply, uint8_t cap)
{
    app_stop(HMV_STATUS_ERROR_STOP);
    return hmv_encode_error(reply, cap, req->seq, code, req->type);
}

uint8_t app_handle(app_link_t HMV_NEAR *l, const hmv_frame_t HMV_NEAR *req, uint8_t HMV_NEAR *reply, uint8_t cap)
{
    hmv_speed_t sp;
    hmv_encoders_t enc;
    hmv_version_t ver;
    hmv_status_t st;
    uint16_t ms;
    uint8_t on;
    uint8_t expected;

    if (req->type >= 0x80u) { return error_reply(req, HMV_ERR_NOT_REQUEST, reply, cap); }
    expected = hmv_type_payload_len(req->type);
    if (expected == 0xFFu || req->len != expected) {
        return error_reply(req, HMV_ERR_BAD_LENGTH, reply, cap);
    }

    switch (req->type) {
    case HMV_MSG_PING:
        ver.protocol = HMV_PROTOCOL_VERSION;
        ver.fw_major = FW_VERSION_MAJOR;
        ver.fw_minor = FW_VERSION_MINOR;
        ver.transports = app.transports;
        ver.boot_id = board_boot_id();
        return hmv_encode_version(reply, cap, req->seq, &ver);

    case HMV_MSG_SET_SPEED:
        hmv_decode_set_speed(req, &sp);
        if (sp.left < HMV_SPEED_MIN || sp.left > HMV_SPEED_MAX || sp.right < HMV_SPEED_MIN ||
            sp.right > HMV_SPEED_MAX) {
            return error_reply(req, HMV_ERR_RANGE, reply, cap);
        }
        if (!app.servo_power && (sp.left != 0 || sp.right != 0)) {
            return error_reply(req, HMV_ERR_POWER_OFF, reply, cap);
        }
        app.speed_left = sp.left;
        app.speed_right = sp.right;
        app.flags &= (uint8_t) ~(HMV_STATUS_TIMED_OUT | HMV_STATUS_ERROR_STOP);
        cmdto_kick(&app.timeout, board_now());
        app.poll_due = 1;
        apply_speeds();
        return hmv_encode_ack(reply, cap, req->seq, req->type);

    case HMV_MSG_GET_ENCODERS:
        board_read_encoders(&enc);
        enc.boot_id = board_boot_id();
        return hmv_encode_encoders(reply, cap, req->seq, &enc);

    case HMV_MSG_STOP: app_stop(0); return hmv_encode_ack(reply, cap, req->seq, req->type);

    case HMV_MSG_SERVO_POWER:
        hmv_decode_servo_power(req, &on);
        if (on > 1u) { return error_reply(req, HMV_ERR_RANGE, reply, cap); }
        if (!on) { app_stop(0); }
        app.servo_power = on;
        board_servo_power(on);
        return hmv_encode_ack(reply, cap, req->seq, req->type);

    case HMV_MSG_SET_TIMEOUT:
        hmv_decode_set_timeout(req, &ms);
        if (ms < HMV_TIMEOUT_MIN_MS || ms > HMV_TIMEOUT_MAX_MS) {
            return error_reply(req, HMV_ERR_RANGE, reply, cap);
        }
        cmdto_set_period(&app.timeout, ms);
        app.poll_due = 1;
        app.neutral_latched = 0;
        apply_speeds();
        return hmv_encode_ack(reply, cap, req->seq, req->type);

    case HMV_MSG_SET_INTERBYTE:
        hmv_decode_set_interbyte(req, &ms);
        if (ms < HMV_INTERBYTE_MIN_MS || ms > HMV_INTERBYTE_MAX_MS) {
            return error_reply(req, HMV_ERR_RANGE, reply, cap);
        }
        set_interbyte(ms);
        return hmv_encode_ack(reply, cap, req->seq, req->type);

    case HMV_MSG_GET_STATUS:
        st.flags = app.flags;
        if (app.servo_power) { st.flags |= HMV_STATUS_SERVO_POWER; }
        if (board_usb_configured()) { st.flags |= HMV_STATUS_USB_CONFIGURED; }
        st.reset_cause = app.reset_cause;
        st.timeout_ms = app.timeout.period_ms;
        st.speed_left = app.speed_left;
        st.speed_right = app.speed_right;
        st.frames_ok = (uint16_t)l->parser.stats.frames_ok;
        st.frames_bad = (uint16_t)hmv_parser_errors(&l->parser);
        st.frames_unknown = (uint16_t)l->parser.stats.unknown_type;
        st.timeouts = app.timeouts;
        st.boot_id = board_boot_id();
        st.rx_overflows = (uint16_t)(board_rx_overflows(l->id) + (uint16_t)l->parser.stats.overflows);
        st.interbyte_ms = app.interbyte_ms;
        st.retries = app.retries;
        return hmv_encode_status(reply, cap, req->seq, &st);

    case HMV_MSG_RESET_ENCODERS:
        board_reset_encoders();
        return hmv_encode_ack(reply, cap, req->seq, req->type);

    default: return error_reply(req, HMV_ERR_BAD_LENGTH, reply, cap);
    }
}

/* Frames the parser dropped as bad or unknown count as errors: stop. */
static void check_link_errors(app_link_t HMV_NEAR *l)
{
    if (l->parser.drops != l->drops_seen) {
        l->drops_seen = l->parser.drops;
        app_stop(HMV_STATUS_ERROR_STOP);
    }
}

static hmv_frame_t rx_frame;
static uint8_t tx_frame[HMV_MAX_FRAME];

/* The same SEQ, TYPE and payload as the last request on this link, within the
 * retry window and with no stop in between (a retry after the wheels stopped
 * must move them again). */
static uint8_t is_retry(const app_link_t HMV_NEAR *l, uint32_t now)
{
    uint8_t i;
    if (!l->last_valid || l->last_epoch != app.stop_epoch || rx_frame.seq != l->last_seq ||
        rx_frame.type != l->last_type || rx_frame.len != l->last_len || rx_frame.len > APP_MAX_REQUEST_PAYLOAD) {
        return 0;
    }
    if ((uint32_t)(now - l->last_time) > (uint32_t)HMV_RETRY_WINDOW_MS * FW_TICKS_PER_MS) { return 0; }
    for (i = 0; i < rx_frame.len; i++) {
        if (rx_frame.payload[i] != l->last_payload[i]) { return 0; }
    }
    return 1;
}

static void answer(app_link_t HMV_NEAR *l)
{
    uint8_t n;
    uint8_t i;
    uint32_t now = board_now();
    if (is_retry(l, now)) {
        app.retries++;
        l->last_time = now; /* the window slides: a host's later retries are retries too */
        board_link_send(l->id, l->last_reply, l->last_reply_len);
        return;
    }
    n = app_handle(l, &rx_frame, tx_frame, (uint8_t)sizeof(tx_frame));
    if (n == 0u) { return; }
    board_link_send(l->id, tx_frame, n);
    l->last_valid = (uint8_t)(rx_frame.len <= APP_MAX_REQUEST_PAYLOAD);
    l->last_epoch = app.stop_epoch;
    l->last_type = rx_frame.type;
    l->last_seq = rx_frame.seq;
    l->last_len = rx_frame.len;
    for (i = 0; i < rx_frame.len && i < APP_MAX_REQUEST_PAYLOAD; i++) { l->last_payload[i] = rx_frame.payload[i]; }
    l->last_time = now;
    l->last_reply_len = n;
    for (i = 0; i < n; i++) { l->last_reply[i] = tx_frame[i]; }
}

void app_link_rx(app_link_t HMV_NEAR *l, uint8_t byte)
{
    hmv_parser_push(&l->parser, byte);
    if (HMV_PARSER_DUE(&l->parser)) {
        while (hmv_parser_next(&l->parser, &rx_frame)) {
            check_link_errors(l);
            answer(l);
        }
    }
    if (l->parser.drops != l->drops_seen) { check_link_errors(l); } /* push() may drop a candidate too */
}

void app_link_idle(app_link_t HMV_NEAR *l)
{
    if (l->parser.count == 0u) { return; }
    if ((uint32_t)(board_now() - l->last_rx) < app.interbyte_ticks) { return; }
    while (hmv_parser_flush(&l->parser, &rx_frame)) {
        check_link_errors(l);
        answer(l);
    }
    check_link_errors(l);
}

void app_poll(void)
{
    uint8_t latch;
    uint8_t epoch;
    if (app.timeout.state != CMDTO_ARMED) { return; }
    /* The next pulses move only when a pulse starts and the deadline only
     * with a command: nothing to decide in between. */
    epoch = board_pulse_epoch();
    if (epoch == app.poll_epoch && !app.poll_due) { return; }
    app.poll_epoch = epoch;
    app.poll_due = 0;
    if (cmdto_expired(&app.timeout, board_now())) {
        app.timeouts++;
        app_stop(HMV_STATUS_TIMED_OUT);
        return;
    }
    /* A wheel whose next pulse starts at or after the deadline gets its
     * neutral width now: the pulse in progress keeps the speed, the next one
     * is the first at or after the deadline. */
    latch = app.neutral_latched;
    if (!(latch & 1u) && cmdto_due(&app.timeout, board_next_pulse(0))) { latch |= 1u; }
    if (!(latch & 2u) && cmdto_due(&app.timeout, board_next_pulse(1))) { latch |= 2u; }
    if (latch != app.neutral_latched) {
        board_set_pulses_us((latch & 1u) ? SERVO_NEUTRAL_US : servo_pulse_us(app.speed_left, SERVO_LEFT_REVERSED),
                            (latch & 2u) ? SERVO_NEUTRAL_US : servo_pulse_us(app.speed_right, SERVO_RIGHT_REVERSED));
        app.neutral_latched = latch;
    }
}
