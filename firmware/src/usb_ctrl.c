/* usb_ctrl.c - USB endpoint-0 control-request state machine (see usb_ctrl.h). */
#include "usb_ctrl.h"
#include "usb_desc.h"
#include "usb_hw.h"

usbc_t usbc;

/* SETUP packet fields */
static uint8_t bm_request_type;
static uint8_t b_request;
static uint16_t w_value;
static uint16_t w_index;
static uint16_t w_length;

static void stall(void)
{
    usbc.stage = USBC_STALLED;
    usbhw_ep0_stall();
}

static void status_in(void)
{
    usbc.stage = USBC_STATUS_IN;
    usbhw_ep0_send(0, 0, 1);
}

static void send_next(void)
{
    uint8_t n = USB_EP0_SIZE;
    if (usbc.remaining < n) { n = (uint8_t)usbc.remaining; }
    usbhw_ep0_send(usbc.src, n, usbc.toggle);
    usbc.src += n;
    usbc.remaining = (uint16_t)(usbc.remaining - n);
    usbc.toggle ^= 1u;
}

/* Start an IN data stage of at most w_length bytes from src. */
static void data_in(const uint8_t *src, uint16_t avail)
{
    uint16_t n = avail < w_length ? avail : w_length;
    usbc.src = src;
    usbc.remaining = n;
    /* A short transfer whose length is a multiple of the packet size ends
     * with a zero-length packet. */
    usbc.zlp = (uint8_t)(n < w_length && (n % USB_EP0_SIZE) == 0u && n != 0u);
    usbc.toggle = 1;
    usbc.stage = USBC_DATA_IN;
    send_next();
}

static uint8_t valid_endpoint(uint8_t ep)
{
    return (uint8_t)(ep == USB_CDC_NOTIFY_EP || ep == USB_CDC_OUT_EP || ep == USB_CDC_IN_EP);
}

void usbc_reset(void)
{
    usbc.stage = USBC_IDLE;
    usbc.remaining = 0;
    usbc.zlp = 0;
    usbc.new_address = 0xFFu;
    usbc.address = 0;
    usbc.configuration = 0;
    usbc.line_state = 0;
    usbc.line_coding_changed = 0;
    /* 115200 baud, 1 stop bit, no parity, 8 data bits */
    usbc.line_coding[0] = 0x00;
    usbc.line_coding[1] = 0xC2;
    usbc.line_coding[2] = 0x01;
    usbc.line_coding[3] = 0x00;
    usbc.line_coding[4] = 0;
    usbc.line_coding[5] = 0;
    usbc.line_coding[6] = 8;
}

static void standard_request(void)
{
    uint8_t recipient = (uint8_t)(bm_request_type & 0x1Fu);
    uint8_t ep = (uint8_t)(w_index & 0xFFu);
    const uint8_t *desc;
    uint8_t len;

    switch (b_request) {
    case USB_REQ_GET_STATUS:
        if (!(bm_request_type & 0x80u) || w_length == 0u) { break; }
        usbc.reply[0] = 0;
        usbc.reply[1] = 0;
        if (recipient == 0u) { /* device: bus powered, no wake-up */
            data_in(usbc.reply, 2);
            return;
        }
        if (recipient == 1u && usbc.configuration != 0u && ep < USB_NUM_INTERFACES) {
            data_in(usbc.reply, 2);
            return;
        }
        if (recipient == 2u) {
            if ((ep & 0x7Fu) == 0u) {
                data_in(usbc.reply, 2);
                return;
            }
            if (usbc.configuration != 0u && valid_endpoint(ep)) {
                usbc.reply[0] = usbhw_ep_halted(ep);
                data_in(usbc.reply, 2);
                return;
            }
        }
        break;

    case USB_REQ_CLEAR_FEATURE:
    case USB_REQ_SET_FEATURE:
        /* Only ENDPOINT_HALT (feature 0) on the CDC endpoints. */
        if (recipient == 2u && w_value == 0u && usbc.configuration != 0u && valid_endpoint(ep)) {
            usbhw_ep_set_halt(ep, (uint8_t)(b_request == USB_REQ_SET_FEATURE));
            status_in();
            return;
        }
        if (recipient == 2u && w_value == 0u && (ep & 0x7Fu) == 0u) {
            status_in(); /* endpoint 0 halt: nothing to do */
            return;
        }
        break;

    case USB_REQ_SET_ADDRESS:
        if (recipient == 0u && w_value < 128u && w_length == 0u) {
            usbc.new_address = (uint8_t)w_value;
            status_in();
            return;
        }
        break;

    case USB_REQ_GET_DESCRIPTOR:
        if (!(bm_request_type & 0x80u)) { break; }
        switch ((uint8_t)(w_value >> 8)) {
        case USB_DESC_DEVICE: data_in(usb_device_desc, sizeof(usb_device_desc)); return;
        case USB_DESC_CONFIGURATION:
            if ((w_value & 0xFFu) == 0u) {
                data_in(usb_config_desc, USB_CONFIG_DESC_SIZE);
                return;
            }
            break;
        case USB_DESC_STRING:
            if (usb_string_desc((uint8_t)(w_value & 0xFFu), &desc, &len)) {
                data_in(desc, len);
                return;
            }
            break;
        default: /* device qualifier, other speed, ...: full-speed only device */ break;
        }
        break;

    case USB_REQ_GET_CONFIGURATION:
        if ((bm_request_type & 0x80u) && recipient == 0u) {
            usbc.reply[0] = usbc.configuration;
            data_in(usbc.reply, 1);
            return;
        }
        break;

    case USB_REQ_SET_CONFIGURATION:
        if (recipient == 0u && w_value <= 1u) {
            usbc.configuration = (uint8_t)w_value;
            usbhw_configure(usbc.configuration);
            status_in();
            return;
        }
        break;

    case USB_REQ_GET_INTERFACE:
        if ((bm_request_type & 0x80u) && recipient == 1u && usbc.configuration != 0u &&
            w_index < USB_NUM_INTERFACES) {
            usbc.reply[0] = 0; /* only alternate setting 0 */
            data_in(usbc.reply, 1);
            return;
        }
        break;

    case USB_REQ_SET_INTERFACE:
        if (recipient == 1u && usbc.configuration != 0u && w_index < USB_NUM_INTERFACES && w_value == 0u) {
            status_in();
            return;
        }
        break;

    default: break;
    }
    stall();
}

static void class_request(void)
{
    /* CDC requests go to the communication interface (0). */
    if ((bm_request_type & 0x1Fu) != 1u || w_index != 0u) {
        stall();
        return;
    }
    switch (b_request) {
    case CDC_REQ_SET_LINE_CODING:
        if (!(bm_request_type & 0x80u) && w_length == 7u) {
            usbc.out_expected = 7;
            usbc.out_count = 0;
            usbc.stage = USBC_DATA_OUT;
            return; /* the data arrives with usbc_out() */
        }
        break;
    case CDC_REQ_GET_LINE_CODING:
        if (bm_request_type & 0x80u) {
            data_in(usbc.line_coding, 7);
            return;
        }
        break;
    case CDC_REQ_SET_CONTROL_LINE_STATE:
        if (!(bm_request_type & 0x80u) && w_length == 0u) {
            usbc.line_state = w_value;
            status_in();
            return;
        }
        break;
    case CDC_REQ_SEND_BREAK:
        if (!(bm_request_type & 0x80u) && w_length == 0u) {
            status_in();
            return;
        }
        break;
    default: break;
    }
    stall();
}

void usbc_setup(const uint8_t *pkt)
{
    bm_request_type = pkt[0];
    b_request = pkt[1];
    w_value = (uint16_t)(pkt[2] | ((uint16_t)pkt[3] << 8));
    w_index = (uint16_t)(pkt[4] | ((uint16_t)pkt[5] << 8));
    w_length = (uint16_t)(pkt[6] | ((uint16_t)pkt[7] << 8));

    /* A SETUP always starts a new transfer, whatever was in progress. */
    usbc.stage = USBC_IDLE;
    usbc.remaining = 0;
    usbc.zlp = 0;
    usbc.new_address = 0xFFu;
    usbc.request = b_request;

    switch (bm_request_type & 0x60u) {
    case 0x00u: standard_request(); break;
    case 0x20u: class_request(); break;
    default: /* vendor / reserved */ stall(); break;
    }
}

void usbc_in_done(void)
{
    switch (usbc.stage) {
    case USBC_DATA_IN:
        if (usbc.remaining != 0u) {
            send_next();
        } else if (usbc.zlp) {
            usbc.zlp = 0;
            usbhw_ep0_send(0, 0, usbc.toggle);
            usbc.toggle ^= 1u;
        } else {
            usbc.stage = USBC_STATUS_OUT;
        }
        break;
    case USBC_STATUS_IN:
        if (usbc.new_address != 0xFFu) {
            usbc.address = usbc.new_address;
            usbc.new_address = 0xFFu;
            usbhw_set_address(usbc.address);
        }
        usbc.stage = USBC_IDLE;
        break;
    default: break;
    }
}

void usbc_out(const uint8_t *data, uint8_t len)
{
    uint8_t i;
    switch (usbc.stage) {
    case USBC_DATA_OUT:
        for (i = 0; i < len && usbc.out_count < usbc.out_expected; i++) {
            usbc.out_buf[usbc.out_count] = data[i];
            usbc.out_count++;
        }
        if (usbc.out_count >= usbc.out_expected) {
            for (i = 0; i < 7u; i++) { usbc.line_coding[i] = usbc.out_buf[i]; }
            usbc.line_coding_changed = 1;
            status_in();
        }
        break;
    case USBC_DATA_IN:
    case USBC_STATUS_OUT:
        /* Status stage of an IN transfer (possibly cut short by the host). */
        usbc.stage = USBC_IDLE;
        usbc.remaining = 0;
        usbc.zlp = 0;
        break;
    default: break;
    }
}
