/* app.c - request handling of the robot base (see app.h). */
#include "app.h"
#include "board.h"
#include "encoder.h"
#include "fw_config.h"
#include "servo.h"

app_state_t app;

static void apply_speeds(void)
{
    enc_set_direction(&enc_left, app.speed_left);
    enc_set_direction(&enc_right, app.speed_right);
    board_set_pulses_us(servo_pulse_us(app.speed_left, SERVO_LEFT_REVERSED),
                        servo_pulse_us(app.speed_right, SERVO_RIGHT_REVERSED));
}

void app_stop(uint8_t reason)
{
    app.speed_left = 0;
    app.speed_right = 0;
    app.flags |= reason;
    cmdto_disarm(&app.timeout);
    apply_speeds();
}

void app_init(uint8_t reset_cause, uint8_t transports)
{
    app.servo_power = 0;
    app.flags = 0;
    app.reset_cause = reset_cause;
    app.transports = transports;
    app.timeouts = 0;
    cmdto_init(&app.timeout, HMV_TIMEOUT_DEFAULT_MS);
    enc_init(&enc_left);
    enc_init(&enc_right);
    board_servo_power(0);
    app_stop(0);
}

void app_link_init(app_link_t *l, uint8_t id)
{
    hmv_parser_init(&l->parser);
    l->id = id;
    l->bad_seen = 0;
    l->unknown_seen = 0;
    l->idle_ms = 0;
}

static uint8_t error_reply(const hmv_frame_t *req, uint8_t code, uint8_t *reply, uint8_t cap)
{
    app_stop(HMV_STATUS_ERROR_STOP);
    return hmv_encode_error(reply, cap, req->seq, code, req->type);
}

uint8_t app_handle(app_link_t *l, const hmv_frame_t *req, uint8_t *reply, uint8_t cap)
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
        cmdto_kick(&app.timeout);
        apply_speeds();
        return hmv_encode_ack(reply, cap, req->seq, req->type);

    case HMV_MSG_GET_ENCODERS:
        board_read_encoders(&enc);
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
        return hmv_encode_status(reply, cap, req->seq, &st);

    case HMV_MSG_RESET_ENCODERS:
        board_reset_encoders();
        return hmv_encode_ack(reply, cap, req->seq, req->type);

    default: return error_reply(req, HMV_ERR_BAD_LENGTH, reply, cap);
    }
}

/* Frames the parser dropped as bad or unknown count as errors: stop. */
static void check_link_errors(app_link_t *l)
{
    hmv_counter_t bad = hmv_parser_errors(&l->parser);
    hmv_counter_t unknown = l->parser.stats.unknown_type;
    if (bad != l->bad_seen || unknown != l->unknown_seen) {
        l->bad_seen = bad;
        l->unknown_seen = unknown;
        app_stop(HMV_STATUS_ERROR_STOP);
    }
}

static hmv_frame_t rx_frame;
static uint8_t tx_frame[HMV_MAX_FRAME];

static void answer(app_link_t *l)
{
    uint8_t n = app_handle(l, &rx_frame, tx_frame, (uint8_t)sizeof(tx_frame));
    if (n != 0u) { board_link_send(l->id, tx_frame, n); }
}

void app_link_rx(app_link_t *l, uint8_t byte)
{
    l->idle_ms = 0;
    hmv_parser_push(&l->parser, byte);
    while (hmv_parser_next(&l->parser, &rx_frame)) {
        check_link_errors(l);
        answer(l);
    }
    check_link_errors(l);
}

void app_link_tick(app_link_t *l, uint16_t dt_ms)
{
    if (hmv_parser_pending(&l->parser) == 0u) {
        l->idle_ms = 0;
        return;
    }
    l->idle_ms = (uint16_t)(l->idle_ms + dt_ms);
    if (l->idle_ms >= HMV_INTERBYTE_TIMEOUT_MS) {
        l->idle_ms = 0;
        while (hmv_parser_flush(&l->parser, &rx_frame)) {
            check_link_errors(l);
            answer(l);
        }
        check_link_errors(l);
    }
}

void app_tick(uint16_t dt_ms)
{
    if (cmdto_tick(&app.timeout, dt_ms)) {
        app.timeouts++;
        app_stop(HMV_STATUS_TIMED_OUT);
    }
}
