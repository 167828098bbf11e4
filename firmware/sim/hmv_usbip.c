/* hmv_usbip.c - the firmware's USB device logic as a USB/IP device on TCP.
 *
 *     hmv_usbip PORT
 *
 * Serves one device, bus id "1-1", on 127.0.0.1:PORT to a USB/IP host (the
 * protocol of the Linux usbip tools: OP_REQ_DEVLIST, OP_REQ_IMPORT, then
 * CMD_SUBMIT / CMD_UNLINK). Everything the host sees comes from the
 * firmware's own code: the chapter 9 and CDC-ACM control requests and the
 * descriptors (src/usb_ctrl.c, src/usb_desc.c, through the usb_hw.h layer
 * implemented here in place of the SIE), and the request handling of the bulk
 * OUT bytes (src/app.c, the protocol parser) on a fake board whose replies go
 * back on bulk IN. Prints "PORT ready" once listening. Serves one host
 * connection, then exits. */
#define _DEFAULT_SOURCE
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "app.h"
#include "fake_board.h"
#include "usb_ctrl.h"
#include "usb_desc.h"
#include "usb_hw.h"

#define EP0_SIZE 8u

/* ---- usb_hw.h on USB/IP --------------------------------------------------- */
static uint8_t ep0_in[1024];
static unsigned ep0_in_len;
static int ep0_packets; /* IN packets queued by the control logic */
static int ep0_stalled;
static uint8_t configured;
static uint8_t halted[16];

void usbhw_ep0_send(const uint8_t *data, uint8_t len, uint8_t data1)
{
    (void)data1;
    if (ep0_in_len + len <= sizeof ep0_in) {
        memcpy(ep0_in + ep0_in_len, data, len);
        ep0_in_len += len;
    }
    ep0_packets++;
}
void usbhw_ep0_stall(void) { ep0_stalled = 1; }
void usbhw_set_address(uint8_t addr) { fprintf(stderr, "hmv_usbip: address %u\n", addr); }
void usbhw_configure(uint8_t config) { configured = config; }
uint8_t usbhw_ep_halted(uint8_t ep) { return halted[ep & 0x0F]; }
void usbhw_ep_set_halt(uint8_t ep, uint8_t halt) { halted[ep & 0x0F] = halt; }

/* ---- the application on bulk endpoints ------------------------------------ */
static app_link_t usb_link;
static uint8_t bulk_in[4096];
static unsigned bulk_in_len;
void board_link_send(uint8_t id, const uint8_t *d, uint8_t n)
{
    (void)id;
    if (bulk_in_len + n <= sizeof bulk_in) {
        memcpy(bulk_in + bulk_in_len, d, n);
        bulk_in_len += n;
    }
}

/* ---- one control transfer through the firmware's state machine ---------- */
/* Returns the status (0 or -32 = -EPIPE, a stall) and the IN data. */
static int control(const uint8_t setup[8], const uint8_t *out, unsigned out_len, uint8_t *in, unsigned *in_len)
{
    unsigned want = (unsigned)setup[6] | ((unsigned)setup[7] << 8);
    ep0_in_len = 0;
    ep0_packets = 0;
    ep0_stalled = 0;
    usbc_setup(setup);
    if (setup[0] & 0x80u) {
        /* data stage IN: each queued packet is taken by the host, then the
         * zero-length OUT status */
        int guard = 0;
        while (!ep0_stalled && usbc.stage == USBC_DATA_IN && guard++ < 200) { usbc_in_done(); }
        if (!ep0_stalled) { usbc_out(NULL, 0); }
        *in_len = ep0_in_len < want ? ep0_in_len : want;
        memcpy(in, ep0_in, *in_len);
    } else {
        unsigned off = 0;
        while (!ep0_stalled && off < out_len) {
            unsigned n = out_len - off < EP0_SIZE ? out_len - off : EP0_SIZE;
            usbc_out(out + off, (uint8_t)n);
            off += n;
        }
        /* status IN: the zero-length packet, then its completion (an address
         * takes effect here) */
        if (!ep0_stalled) { usbc_in_done(); }
        *in_len = 0;
    }
    if (usbc.line_coding_changed) { usbc.line_coding_changed = 0; }
    return ep0_stalled ? -32 : 0;
}

/* ---- USB/IP wire format (big-endian) -------------------------------------- */
static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}
static void put16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
}
static uint32_t get32(const uint8_t *p)
{
    return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | p[3];
}
static int readn(int fd, uint8_t *b, size_t n)
{
    size_t got = 0;
    while (got < n) {
        ssize_t r = read(fd, b + got, n - got);
        if (r <= 0) return -1;
        got += (size_t)r;
    }
    return 0;
}
static int writen(int fd, const uint8_t *b, size_t n)
{
    return write(fd, b, n) == (ssize_t)n ? 0 : -1;
}

/* struct usbip_usb_device: 312 bytes, from the firmware's device and
 * configuration descriptors */
static void device_info(uint8_t *p)
{
    const uint8_t *dd = usb_device_desc;
    const uint8_t *cd = usb_config_desc;
    memset(p, 0, 312);
    strcpy((char *)p, "/sys/devices/harmonav/usb1/1-1");
    strcpy((char *)p + 256, "1-1");
    put32(p + 288, 1);                           /* busnum */
    put32(p + 292, 2);                           /* devnum */
    put32(p + 296, 2);                           /* speed: USB_SPEED_FULL */
    put16(p + 300, (uint16_t)(dd[8] | dd[9] << 8));   /* idVendor */
    put16(p + 302, (uint16_t)(dd[10] | dd[11] << 8)); /* idProduct */
    put16(p + 304, (uint16_t)(dd[12] | dd[13] << 8)); /* bcdDevice */
    p[306] = dd[4];
    p[307] = dd[5];
    p[308] = dd[6];
    p[309] = cd[5];  /* bConfigurationValue */
    p[310] = dd[17]; /* bNumConfigurations */
    p[311] = cd[4];  /* bNumInterfaces */
}

static void interfaces(uint8_t *p, unsigned *n)
{
    /* walk the configuration descriptor for interface descriptors */
    const uint8_t *cd = usb_config_desc;
    unsigned total = (unsigned)(cd[2] | cd[3] << 8), i = 0;
    *n = 0;
    while (i + 1 < total && cd[i] != 0) {
        if (cd[i + 1] == 4u) {
            p[4 * *n + 0] = cd[i + 5];
            p[4 * *n + 1] = cd[i + 6];
            p[4 * *n + 2] = cd[i + 7];
            p[4 * *n + 3] = 0;
            (*n)++;
        }
        i += cd[i];
    }
}

static int serve(int fd)
{
    uint8_t h[48];
    uint8_t buf[8 + 312 + 64];
    for (;;) { /* operations phase */
        if (readn(fd, h, 8) < 0) return 0;
        uint16_t code = (uint16_t)(h[2] << 8 | h[3]);
        if (code == 0x8005) { /* OP_REQ_DEVLIST */
            uint8_t ifs[64];
            unsigned nif;
            interfaces(ifs, &nif);
            put16(buf, 0x0111);
            put16(buf + 2, 0x0005);
            put32(buf + 4, 0);
            put32(buf + 8, 1);
            device_info(buf + 12);
            memcpy(buf + 12 + 312, ifs, 4 * nif);
            if (writen(fd, buf, 12 + 312 + 4 * nif) < 0) return -1;
            return 0; /* the host closes after a listing */
        }
        if (code == 0x8003) { /* OP_REQ_IMPORT */
            uint8_t busid[32];
            if (readn(fd, busid, 32) < 0) return -1;
            int ok = strncmp((const char *)busid, "1-1", 32) == 0;
            put16(buf, 0x0111);
            put16(buf + 2, 0x0003);
            put32(buf + 4, ok ? 0 : 1);
            if (!ok) return writen(fd, buf, 8);
            device_info(buf + 8);
            if (writen(fd, buf, 8 + 312) < 0) return -1;
            usbc_reset();
            break;
        }
        fprintf(stderr, "hmv_usbip: unknown operation 0x%04x\n", code);
        return -1;
    }
    for (;;) { /* URB phase */
        static uint8_t data[65536];
        static uint8_t reply[48 + 65536];
        if (readn(fd, h, 48) < 0) return 0;
        uint32_t cmd = get32(h), seq = get32(h + 4), devid = get32(h + 8), dir = get32(h + 12), ep = get32(h + 16);
        memset(reply, 0, 48);
        if (cmd == 2) { /* CMD_UNLINK: every URB completes at once here */
            put32(reply, 4);
            put32(reply + 4, seq);
            put32(reply + 8, devid);
            if (writen(fd, reply, 48) < 0) return -1;
            continue;
        }
        if (cmd != 1) return -1;
        uint32_t len = get32(h + 24);
        if (len > sizeof data) return -1;
        if (dir == 0 && len && readn(fd, data, len) < 0) return -1;
        unsigned in_len = 0;
        int status = 0;
        if (ep == 0) {
            status = control(h + 40, data, dir == 0 ? len : 0, reply + 48, &in_len);
        } else if (ep == 2 && dir == 0) { /* bulk OUT: the protocol's bytes */
            if (!configured) {
                status = -32;
            } else {
                app_link_heard(&usb_link, board.now);
                for (uint32_t i = 0; i < len; i++) app_link_rx(&usb_link, data[i]);
            }
        } else if (ep == 2 && dir == 1) { /* bulk IN: the replies */
            in_len = bulk_in_len < len ? bulk_in_len : len;
            memcpy(reply + 48, bulk_in, in_len);
            memmove(bulk_in, bulk_in + in_len, bulk_in_len - in_len);
            bulk_in_len -= in_len;
        } else if (ep == 1 && dir == 1) { /* notification endpoint: nothing to say */
            in_len = 0;
        } else {
            status = -32;
        }
        put32(reply, 3);
        put32(reply + 4, seq);
        put32(reply + 8, devid);
        put32(reply + 12, dir);
        put32(reply + 16, ep);
        put32(reply + 20, (uint32_t)status);
        put32(reply + 24, dir == 1 ? in_len : (status ? 0 : len));
        if (writen(fd, reply, 48 + (dir == 1 ? in_len : 0)) < 0) return -1;
    }
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: hmv_usbip PORT\n");
        return 2;
    }
    int port = atoi(argv[1]);
    board.boot_id = 0x1234;
    app_init(HMV_RESET_POWER_ON, HMV_TRANSPORT_USB_CDC);
    app_link_init(&usb_link, 1);
    int s = socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    setsockopt(s, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    struct sockaddr_in a;
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_port = htons((uint16_t)port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (bind(s, (struct sockaddr *)&a, sizeof a) < 0 || listen(s, 4) < 0) {
        perror("hmv_usbip");
        return 1;
    }
    printf("%d ready\n", port);
    fflush(stdout);
    for (;;) { /* a listing connection, then the importing one */
        int c = accept(s, NULL, NULL);
        if (c < 0) return 1;
        setsockopt(c, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        uint8_t peek[8];
        if (recv(c, peek, 8, MSG_PEEK) == 8 && peek[2] == 0x80 && peek[3] == 0x05) {
            serve(c);
            close(c);
            continue;
        }
        int r = serve(c);
        close(c);
        return r < 0 ? 1 : 0;
    }
}
