/* usb_desc.h - USB descriptors of the robot base: a CDC-ACM virtual serial
 * port in the two-interface layout (communication interface with the CDC
 * functional descriptors and an interrupt notification endpoint, data
 * interface with a bulk OUT / bulk IN pair). */
#ifndef HMV_USB_DESC_H
#define HMV_USB_DESC_H

#include <stdint.h>

#define USB_EP0_SIZE   8u
#define USB_VID        0x1209u /* pid.codes */
#define USB_PID        0x0001u /* pid.codes test PID: replace before distributing */
#define USB_BCD_DEVICE 0x0100u

#define USB_CDC_NOTIFY_EP   0x81u /* interrupt IN */
#define USB_CDC_NOTIFY_SIZE 16u
#define USB_CDC_OUT_EP      0x02u /* bulk OUT */
#define USB_CDC_IN_EP       0x82u /* bulk IN  */
#define USB_CDC_BULK_SIZE   64u

#define USB_NUM_INTERFACES   2u
#define USB_NUM_STRINGS      4u
#define USB_CONFIG_DESC_SIZE 67u

extern const uint8_t usb_device_desc[18];
extern const uint8_t usb_config_desc[USB_CONFIG_DESC_SIZE];

/* String descriptor by index (0 = language IDs): returns 1 and sets desc and
 * len, or returns 0 for an unknown index. */
uint8_t usb_string_desc(uint8_t index, const uint8_t **desc, uint8_t *len);

#endif
