# harmonav robot-base firmware (PIC18F4550, SDCC pic16).
#
#   make            build build/harmonav.hex (+ .cod for gpsim), print flash/RAM use
#   make test       host unit tests, fuzzing, sdcc build and gpsim tests (via CMake/ctest)
#   make toolchain  build or check the cached SDCC (tools/build-sdcc.sh)
#   make clean
#
# Options: USB=0 builds without the USB CDC transport (EUSART only);
#          UART=0 without the EUSART. HARMONAV_SDCC_PREFIX picks the SDCC install.

HARMONAV_SDCC_PREFIX ?= /opt/harmonav-sdcc
SDCC     := $(HARMONAV_SDCC_PREFIX)/bin/sdcc
GPLIB    ?= gplib
PYTHON   ?= python3
USB      ?= 1
UART     ?= 1
BUILD    ?= build
NAME     ?= harmonav

DEVDIR   := $(BUILD)/device
OBJDIR   := $(BUILD)/obj-usb$(USB)-uart$(UART)
PROC     := 18f4550
CFLAGS_OPT ?= --opt-code-size --fomit-frame-pointer --optimize-cmp --optimize-df --obanksel=9 --denable-peeps
CFLAGS   := -mpic16 -p$(PROC) --std-c99 --use-non-free -Wa,-w,2 -DHMV_PROTOCOL_DEVICE \
            -Iprotocol -Isrc -I$(DEVDIR) -DFW_WITH_USB=$(USB) -DFW_WITH_UART=$(UART) $(CFLAGS_OPT) $(CFLAGS_EXTRA)
LDFLAGS  := -mpic16 -p$(PROC) --use-non-free -Wl,-w -Wl,-m -L$(DEVDIR) -llibc18f.lib

SRCS     := protocol/hmv_protocol.c src/app.c src/servo.c src/encoder.c \
            src/cmd_timeout.c src/uart_pic18.c src/main_pic18.c
ifeq ($(USB),1)
SRCS     += src/usb_ctrl.c src/usb_desc.c src/usb_pic18.c
endif
OBJS     := $(patsubst %.c,$(OBJDIR)/%.o,$(notdir $(SRCS)))
HEX      := $(BUILD)/$(NAME).hex
vpath %.c protocol src

.PHONY: all toolchain test clean size
all: $(HEX) size

# Checked on every build (instant when the cached SDCC is usable).
toolchain:
	@HARMONAV_SDCC_PREFIX=$(HARMONAV_SDCC_PREFIX) tools/build-sdcc.sh

$(DEVDIR)/pic18f4550.h $(DEVDIR)/pic18f4550.c: tools/gen_device.py | toolchain
	$(PYTHON) tools/gen_device.py $(DEVDIR)

$(DEVDIR)/pic18f4550.o: $(DEVDIR)/pic18f4550.c $(DEVDIR)/pic18f4550.h
	$(SDCC) -mpic16 -p$(PROC) --use-non-free -Wa,-w,2 -I$(DEVDIR) -c $< -o $@

$(DEVDIR)/libdev$(PROC).lib: $(DEVDIR)/pic18f4550.o
	rm -f $@
	$(GPLIB) -c $@ $<

$(OBJDIR)/%.o: %.c $(DEVDIR)/pic18f4550.h $(wildcard protocol/*.h src/*.h) | toolchain
	@mkdir -p $(OBJDIR)
	$(SDCC) $(CFLAGS) -c $< -o $@

$(HEX): $(OBJS) $(DEVDIR)/libdev$(PROC).lib
	$(SDCC) $(LDFLAGS) -o $@ $(OBJS)

size: $(HEX)
	@$(PYTHON) tools/mem_report.py $(HEX) $(BUILD)/$(NAME).map

test:
	cmake -S . -B $(BUILD)/host -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build $(BUILD)/host -j2
	ctest --test-dir $(BUILD)/host --output-on-failure

clean:
	rm -rf $(BUILD)
