/* test_usb.c - USB control requests driven by hand-built SETUP packets through
 * a fake hardware layer: the enumeration sequence of a host, CDC class
 * requests, and stalls on unsupported requests. */
#include <stdint.h>
#include <string.h>
#include "check.h"
#include "usb_ctrl.h"
#include "usb_desc.h"
#include "usb_hw.h"

/* ---- fake hardware layer ---- */
typedef struct {
    uint8_t data[8];
    uint8_t len;
    uint8_t data1;
} in_pkt_t;
static struct {
    in_pkt_t pending; /* IN packet queued and not yet taken by the host */
    int has_pending;
    int stalled;
    int address;
    int config;
    int configure_calls;
    uint8_t halted[256];
} hw;

void usbhw_ep0_send(const uint8_t *data, uint8_t len, uint8_t data1)
{
    CHECK(len <= USB_EP0_SIZE);
    CHECK(!hw.has_pending); /* never two packets queued at once */
    if (len) memcpy(hw.pending.data, data, len);
    hw.pending.len = len;
    hw.pending.data1 = data1;
    hw.has_pending = 1;
}
void usbhw_ep0_stall(void) { hw.stalled = 1; }
void usbhw_set_address(uint8_t a) { hw.address = a; }
void usbhw_configure(uint8_t c)
{
    hw.config = c;
    hw.configure_calls++;
}
uint8_t usbhw_ep_halted(uint8_t ep) { return hw.halted[ep]; }
void usbhw_ep_set_halt(uint8_t ep, uint8_t h) { hw.halted[ep] = h; }

/* ---- a tiny host ---- */
static void setup(uint8_t bm, uint8_t req, uint16_t value, uint16_t index, uint16_t length)
{
    uint8_t p[8] = {bm,
                    req,
                    (uint8_t)value,
                    (uint8_t)(value >> 8),
                    (uint8_t)index,
                    (uint8_t)(index >> 8),
                    (uint8_t)length,
                    (uint8_t)(length >> 8)};
    hw.stalled = 0;
    hw.has_pending = 0;
    usbc_setup(p);
}

/* Control read: collect the data stage, check toggles, do the status stage.
 * Returns the byte count, or -1 on stall. */
static int control_read(uint8_t bm, uint8_t req, uint16_t value, uint16_t index, uint16_t length,
                        uint8_t *out, int *packets)
{
    int n = 0, k = 0;
    setup(bm, req, value, index, length);
    if (hw.stalled) return -1;
    uint8_t toggle = 1;
    for (;;) {
        if (!hw.has_pending) {
            CHECK(0); /* device left the host waiting */
            return n;
        }
        in_pkt_t p = hw.pending;
        hw.has_pending = 0;
        CHECK_EQ(p.data1, toggle);
        toggle ^= 1;
        memcpy(out + n, p.data, p.len);
        n += p.len;
        k++;
        usbc_in_done();
        if (p.len < USB_EP0_SIZE || n >= length) break;
    }
    CHECK(!hw.has_pending); /* nothing more after the end of the data stage */
    CHECK_EQ(usbc.stage, USBC_STATUS_OUT);
    usbc_out(NULL, 0); /* host's zero-length status packet */
    CHECK_EQ(usbc.stage, USBC_IDLE);
    if (packets) *packets = k;
    return n;
}

/* Control write without data: expect a zero-length DATA1 status IN. */
/* The status stage of a request without data, or after its OUT data: a zero-length DATA1 IN
 * packet, sent; the control endpoint idle again. */
static void status_stage_done(void)
{
    CHECK(hw.has_pending);
    CHECK_EQ(hw.pending.len, 0);
    CHECK_EQ(hw.pending.data1, 1);
    hw.has_pending = 0;
    usbc_in_done();
    CHECK_EQ(usbc.stage, USBC_IDLE);
}

static int control_nodata(uint8_t bm, uint8_t req, uint16_t value, uint16_t index)
{
    setup(bm, req, value, index, 0);
    if (hw.stalled) return -1;
    status_stage_done();
    return 0;
}

static void test_enumeration(void)
{
    uint8_t buf[512];
    int packets = 0;
    memset(&hw, 0, sizeof hw);
    usbc_reset();

    /* Linux first asks for 64 bytes of the device descriptor at address 0. */
    int n = control_read(0x80, USB_REQ_GET_DESCRIPTOR, 0x0100, 0, 64, buf, &packets);
    CHECK_EQ(n, 18);
    CHECK_EQ(packets, 3); /* 8 + 8 + 2 */
    CHECK_EQ(buf[0], 18);
    CHECK_EQ(buf[1], 1);
    CHECK_EQ(buf[2] | (buf[3] << 8), 0x0200);
    CHECK_EQ(buf[4], 0x02); /* CDC device class */
    CHECK_EQ(buf[7], USB_EP0_SIZE);
    CHECK_EQ(buf[8] | (buf[9] << 8), USB_VID);
    CHECK_EQ(buf[17], 1);

    /* SET_ADDRESS takes effect only after the status stage. */
    setup(0x00, USB_REQ_SET_ADDRESS, 23, 0, 0);
    CHECK(!hw.stalled);
    CHECK_EQ(hw.address, 0);
    CHECK(hw.has_pending);
    CHECK_EQ(hw.pending.len, 0);
    hw.has_pending = 0;
    usbc_in_done();
    CHECK_EQ(hw.address, 23);

    /* Full device descriptor with the exact length: no zero-length packet. */
    n = control_read(0x80, USB_REQ_GET_DESCRIPTOR, 0x0100, 0, 18, buf, &packets);
    CHECK_EQ(n, 18);

    /* Configuration descriptor: header first, then the whole thing. */
    n = control_read(0x80, USB_REQ_GET_DESCRIPTOR, 0x0200, 0, 9, buf, &packets);
    CHECK_EQ(n, 9);
    CHECK_EQ(packets, 2);
    uint16_t total = (uint16_t)(buf[2] | (buf[3] << 8));
    CHECK_EQ(total, USB_CONFIG_DESC_SIZE);
    n = control_read(0x80, USB_REQ_GET_DESCRIPTOR, 0x0200, 0, 255, buf, &packets);
    CHECK_EQ(n, total);
    CHECK_EQ(packets, (total + 7) / 8);

    /* Walk the descriptors: every bLength chains exactly to wTotalLength, and
     * the CDC pieces are there. */
    int pos = 0, ifaces = 0, eps = 0, cdc_header = 0, cdc_union = 0, cdc_acm = 0;
    int bulk_in = 0, bulk_out = 0, intr_in = 0;
    while (pos < n) {
        uint8_t len = buf[pos], type = buf[pos + 1];
        CHECK(len >= 2);
        if (len < 2) break;
        if (type == 4) ifaces++;
        if (type == 5) {
            eps++;
            uint8_t addr = buf[pos + 2], attr = buf[pos + 3];
            uint16_t mps = (uint16_t)(buf[pos + 4] | (buf[pos + 5] << 8));
            if (attr == 2 && (addr & 0x80)) bulk_in = mps;
            if (attr == 2 && !(addr & 0x80)) bulk_out = mps;
            if (attr == 3 && (addr & 0x80)) intr_in = 1;
        }
        if (type == 0x24 && buf[pos + 2] == 0x00) cdc_header = 1;
        if (type == 0x24 && buf[pos + 2] == 0x02) cdc_acm = 1;
        if (type == 0x24 && buf[pos + 2] == 0x06) cdc_union = 1;
        pos += len;
    }
    CHECK_EQ(pos, n);
    CHECK_EQ(ifaces, buf[4]);
    CHECK_EQ(ifaces, 2);
    CHECK_EQ(eps, 3);
    CHECK(cdc_header && cdc_acm && cdc_union && intr_in);
    CHECK_EQ(bulk_in, 64);
    CHECK_EQ(bulk_out, 64);

    /* Strings: language IDs, then product string in UTF-16LE. */
    n = control_read(0x80, USB_REQ_GET_DESCRIPTOR, 0x0300, 0, 255, buf, &packets);
    CHECK_EQ(n, 4);
    CHECK_EQ(buf[2] | (buf[3] << 8), 0x0409);
    n = control_read(0x80, USB_REQ_GET_DESCRIPTOR, 0x0302, 0x0409, 255, buf, &packets);
    CHECK_EQ(n, buf[0]);
    CHECK_EQ(buf[1], 3);
    CHECK_EQ(buf[2], 'h');
    CHECK_EQ(buf[3], 0);
    /* String of 40 bytes (a multiple of 8) asked with a larger wLength: the
     * data stage must end with a zero-length packet. */
    CHECK_EQ(buf[0], 40);
    setup(0x80, USB_REQ_GET_DESCRIPTOR, 0x0302, 0x0409, 255);
    int zlp_seen = 0, got = 0;
    for (int i = 0; i < 10 && hw.has_pending; i++) {
        in_pkt_t p = hw.pending;
        hw.has_pending = 0;
        got += p.len;
        usbc_in_done();
        if (p.len == 0) {
            zlp_seen = 1;
            break;
        }
    }
    CHECK_EQ(got, 40);
    CHECK(zlp_seen);
    usbc_out(NULL, 0);

    /* Unsupported: device qualifier (full-speed device), unknown string, vendor. */
    CHECK_EQ(control_read(0x80, USB_REQ_GET_DESCRIPTOR, 0x0600, 0, 10, buf, NULL), -1);
    CHECK_EQ(control_read(0x80, USB_REQ_GET_DESCRIPTOR, 0x0309, 0, 10, buf, NULL), -1);
    CHECK_EQ(control_read(0xC0, 0x55, 0, 0, 4, buf, NULL), -1);
    CHECK_EQ(control_nodata(0x40, 0x01, 0, 0), -1);
    /* Interface requests before configuration stall. */
    CHECK_EQ(control_read(0x81, USB_REQ_GET_INTERFACE, 0, 0, 1, buf, NULL), -1);

    /* SET_CONFIGURATION 1 enables the CDC endpoints. */
    CHECK_EQ(control_nodata(0x00, USB_REQ_SET_CONFIGURATION, 1, 0), 0);
    CHECK_EQ(hw.config, 1);
    CHECK_EQ(usbc.configuration, 1);
    CHECK_EQ(control_nodata(0x00, USB_REQ_SET_CONFIGURATION, 2, 0), -1);
    n = control_read(0x80, USB_REQ_GET_CONFIGURATION, 0, 0, 1, buf, NULL);
    CHECK_EQ(n, 1);
    CHECK_EQ(buf[0], 1);
    n = control_read(0x80, USB_REQ_GET_STATUS, 0, 0, 2, buf, NULL);
    CHECK_EQ(n, 2);
    CHECK_EQ(buf[0], 0);
    n = control_read(0x81, USB_REQ_GET_INTERFACE, 0, 1, 1, buf, NULL);
    CHECK_EQ(n, 1);
    CHECK_EQ(buf[0], 0);
    CHECK_EQ(control_nodata(0x01, USB_REQ_SET_INTERFACE, 0, 1), 0);
    CHECK_EQ(control_nodata(0x01, USB_REQ_SET_INTERFACE, 1, 1), -1);

    /* Endpoint halt feature. */
    CHECK_EQ(control_nodata(0x02, USB_REQ_SET_FEATURE, 0, 0x82), 0);
    n = control_read(0x82, USB_REQ_GET_STATUS, 0, 0x82, 2, buf, NULL);
    CHECK_EQ(buf[0], 1);
    CHECK_EQ(control_nodata(0x02, USB_REQ_CLEAR_FEATURE, 0, 0x82), 0);
    n = control_read(0x82, USB_REQ_GET_STATUS, 0, 0x82, 2, buf, NULL);
    CHECK_EQ(buf[0], 0);
    CHECK_EQ(control_read(0x82, USB_REQ_GET_STATUS, 0, 0x85, 2, buf, NULL), -1);
    /* Remote wake-up is not offered. */
    CHECK_EQ(control_nodata(0x00, USB_REQ_SET_FEATURE, 1, 0), -1);
}

static void test_cdc_requests(void)
{
    uint8_t buf[64];
    memset(&hw, 0, sizeof hw);
    usbc_reset();
    control_nodata(0x00, USB_REQ_SET_CONFIGURATION, 1, 0);

    /* GET_LINE_CODING: default 115200 8N1. */
    int n = control_read(0xA1, CDC_REQ_GET_LINE_CODING, 0, 0, 7, buf, NULL);
    CHECK_EQ(n, 7);
    CHECK_EQ(buf[0] | (buf[1] << 8) | (buf[2] << 16) | ((uint32_t)buf[3] << 24), 115200);
    CHECK_EQ(buf[4], 0);
    CHECK_EQ(buf[5], 0);
    CHECK_EQ(buf[6], 8);

    /* SET_LINE_CODING 9600 7E2: data stage OUT, then status IN. */
    setup(0x21, CDC_REQ_SET_LINE_CODING, 0, 0, 7);
    CHECK(!hw.stalled);
    CHECK(!hw.has_pending);
    CHECK_EQ(usbc.stage, USBC_DATA_OUT);
    uint8_t lc[7] = {0x80, 0x25, 0x00, 0x00, 2, 2, 7};
    usbc_out(lc, 7);
    status_stage_done();
    CHECK(usbc.line_coding_changed);
    n = control_read(0xA1, CDC_REQ_GET_LINE_CODING, 0, 0, 7, buf, NULL);
    CHECK_EQ(n, 7);
    CHECK(memcmp(buf, lc, 7) == 0);

    /* Data stage split in two OUT packets. */
    setup(0x21, CDC_REQ_SET_LINE_CODING, 0, 0, 7);
    uint8_t lc2[7] = {0x00, 0xC2, 0x01, 0x00, 0, 0, 8};
    usbc_out(lc2, 4);
    CHECK(!hw.has_pending);
    usbc_out(lc2 + 4, 3);
    CHECK(hw.has_pending);
    hw.has_pending = 0;
    usbc_in_done();
    CHECK(memcmp(usbc.line_coding, lc2, 7) == 0);

    /* SET_CONTROL_LINE_STATE: DTR + RTS. */
    CHECK_EQ(control_nodata(0x21, CDC_REQ_SET_CONTROL_LINE_STATE, 0x0003, 0), 0);
    CHECK_EQ(usbc.line_state, 3);
    CHECK_EQ(control_nodata(0x21, CDC_REQ_SEND_BREAK, 100, 0), 0);
    /* Wrong interface, wrong length, unknown class request: stall. */
    CHECK_EQ(control_nodata(0x21, CDC_REQ_SET_CONTROL_LINE_STATE, 0x0003, 1), -1);
    setup(0x21, CDC_REQ_SET_LINE_CODING, 0, 0, 6);
    CHECK(hw.stalled);
    CHECK_EQ(control_nodata(0x21, 0x7F, 0, 0), -1);
    /* A new SETUP after a stall is handled normally. */
    n = control_read(0xA1, CDC_REQ_GET_LINE_CODING, 0, 0, 7, buf, NULL);
    CHECK_EQ(n, 7);

    /* SETUP in the middle of a data stage aborts it. */
    setup(0x80, USB_REQ_GET_DESCRIPTOR, 0x0200, 0, 255);
    hw.has_pending = 0;
    usbc_in_done();
    n = control_read(0x80, USB_REQ_GET_DESCRIPTOR, 0x0100, 0, 18, buf, NULL);
    CHECK_EQ(n, 18);
    CHECK_EQ(buf[1], 1);

    /* Bus reset: back to address 0, unconfigured. */
    usbc_reset();
    CHECK_EQ(usbc.configuration, 0);
    CHECK_EQ(usbc.address, 0);
}

int main(void)
{
    RUN(test_enumeration);
    RUN(test_cdc_requests);
    return check_summary("test_usb");
}
