/* usb_hw.h - the small hardware layer under the USB control-request logic.
 * Implemented on the PIC18F4550 SIE by usb_pic18.c and by a fake in the
 * host tests (firmware/tests/test_usb.c). */
#ifndef HMV_USB_HW_H
#define HMV_USB_HW_H

#include <stdint.h>

/* Queue one IN packet of len (<= USB_EP0_SIZE) bytes on endpoint 0 with the
 * given data toggle (0 = DATA0, 1 = DATA1). data may point to flash. */
void usbhw_ep0_send(const uint8_t *data, uint8_t len, uint8_t data1);
/* Answer the current control transfer with STALL (cleared by the next SETUP). */
void usbhw_ep0_stall(void);
/* Program the device address (called after the status stage). */
void usbhw_set_address(uint8_t addr);
/* Enable (config 1) or disable (0) the CDC endpoints. */
void usbhw_configure(uint8_t config);
/* Halt feature of a non-control endpoint (address with direction bit). */
uint8_t usbhw_ep_halted(uint8_t ep);
void usbhw_ep_set_halt(uint8_t ep, uint8_t halt);

#endif
