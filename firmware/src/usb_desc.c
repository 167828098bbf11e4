/* usb_desc.c - USB descriptors (see usb_desc.h). On SDCC pic16 const data
 * lives in flash and is read through generic pointers. */
#include "usb_desc.h"

#define LO(x) ((uint8_t)((x)&0xFFu))
#define HI(x) ((uint8_t)(((x) >> 8) & 0xFFu))

const uint8_t usb_device_desc[18] = {
    18,
    0x01, /* bLength, DEVICE                                  */
    0x00,
    0x02, /* bcdUSB 2.00                                      */
    0x02,
    0x00,
    0x00,         /* class CDC (communications), subclass, protocol   */
    USB_EP0_SIZE, /* bMaxPacketSize0                                  */
    LO(USB_VID),
    HI(USB_VID),
    LO(USB_PID),
    HI(USB_PID),
    LO(USB_BCD_DEVICE),
    HI(USB_BCD_DEVICE),
    1,
    2,
    3, /* iManufacturer, iProduct, iSerialNumber           */
    1  /* bNumConfigurations                               */
};

const uint8_t usb_config_desc[USB_CONFIG_DESC_SIZE] = {
    /* configuration */
    9, 0x02, LO(USB_CONFIG_DESC_SIZE), HI(USB_CONFIG_DESC_SIZE), USB_NUM_INTERFACES, 1,
    0,    /* bNumInterfaces, bConfigurationValue, iConfiguration */
    0x80, /* bus powered, no remote wake-up */
    250,  /* bMaxPower 500 mA */
    /* interface 0: communication class, abstract control model, AT commands */
    9, 0x04, 0, 0, 1, 0x02, 0x02, 0x01, 0,
    /* CDC header functional descriptor, CDC 1.10 */
    5, 0x24, 0x00, 0x10, 0x01,
    /* call management: no call management, data interface 1 */
    5, 0x24, 0x01, 0x00, 1,
    /* abstract control management: line coding + control line state + serial state */
    4, 0x24, 0x02, 0x02,
    /* union: master interface 0, slave interface 1 */
    5, 0x24, 0x06, 0, 1,
    /* endpoint 1 IN, interrupt, notifications */
    7, 0x05, USB_CDC_NOTIFY_EP, 0x03, LO(USB_CDC_NOTIFY_SIZE), HI(USB_CDC_NOTIFY_SIZE), 255,
    /* interface 1: CDC data */
    9, 0x04, 1, 0, 2, 0x0A, 0x00, 0x00, 0,
    /* endpoint 2 OUT, bulk */
    7, 0x05, USB_CDC_OUT_EP, 0x02, LO(USB_CDC_BULK_SIZE), HI(USB_CDC_BULK_SIZE), 0,
    /* endpoint 2 IN, bulk */
    7, 0x05, USB_CDC_IN_EP, 0x02, LO(USB_CDC_BULK_SIZE), HI(USB_CDC_BULK_SIZE), 0};

static const uint8_t str0[4] = {4, 0x03, 0x09, 0x04}; /* English (United States) */
static const uint8_t str1[18] = {18, 0x03, 'h', 0, 'a', 0, 'r', 0, 'm', 0, 'o', 0, 'n', 0, 'a', 0, 'v', 0};
static const uint8_t str2[40] = {40,  0x03, 'h', 0, 'a', 0, 'r', 0, 'm', 0, 'o', 0, 'n', 0,
                                 'a', 0,    'v', 0, ' ', 0, 'r', 0, 'o', 0, 'b', 0, 'o', 0,
                                 't', 0,    ' ', 0, 'b', 0, 'a', 0, 's', 0, 'e', 0};
static const uint8_t str3[10] = {10, 0x03, '0', 0, '0', 0, '0', 0, '1', 0};

uint8_t usb_string_desc(uint8_t index, const uint8_t **desc, uint8_t *len)
{
    switch (index) {
    case 0: *desc = str0; break;
    case 1: *desc = str1; break;
    case 2: *desc = str2; break;
    case 3: *desc = str3; break;
    default: return 0;
    }
    *len = (*desc)[0];
    return 1;
}
