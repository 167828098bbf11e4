;--------------------------------------------------------
; File Created by SDCC : free open source ANSI-C Compiler
; Version 4.2.0 #13081 (Linux)
;--------------------------------------------------------
; PIC16 port for the Microchip 16-bit core micros
;--------------------------------------------------------
	list	p=18f4550
	radix	dec


;--------------------------------------------------------
; public variables in this module
;--------------------------------------------------------
	global	_usbc_reset
	global	_usbc_setup
	global	_usbc_in_done
	global	_usbc_out
	global	_usbc

;--------------------------------------------------------
; extern variables in this module
;--------------------------------------------------------
	extern	__gptrget1
	extern	_usb_string_desc
	extern	_usbhw_ep0_send
	extern	_usbhw_ep0_stall
	extern	_usbhw_set_address
	extern	_usbhw_configure
	extern	_usbhw_ep_halted
	extern	_usbhw_ep_set_halt
	extern	_usb_device_desc
	extern	_usb_config_desc

;--------------------------------------------------------
;	Equates to used internal registers
;--------------------------------------------------------
STATUS	equ	0xfd8
PCL	equ	0xff9
PCLATH	equ	0xffa
PCLATU	equ	0xffb
WREG	equ	0xfe8
FSR0L	equ	0xfe9
FSR0H	equ	0xfea
FSR1L	equ	0xfe1
FSR2L	equ	0xfd9
INDF0	equ	0xfef
POSTINC1	equ	0xfe6
POSTDEC1	equ	0xfe5
PREINC1	equ	0xfe4
PLUSW2	equ	0xfdb
PRODL	equ	0xff3


; Internal registers
.registers	udata_ovr	0x0000
r0x00	res	1
r0x01	res	1
r0x02	res	1
r0x03	res	1
r0x04	res	1
r0x05	res	1
r0x06	res	1
r0x07	res	1
r0x08	res	1

udata_usb_ctrl_0	udata
_bm_request_type	res	1

udata_usb_ctrl_1	udata
_b_request	res	1

udata_usb_ctrl_2	udata
_w_value	res	2

udata_usb_ctrl_3	udata
_w_index	res	2

udata_usb_ctrl_4	udata
_w_length	res	2

udata_usb_ctrl_5	udata
_usbc	res	33

udata_usb_ctrl_6	udata
_standard_request_desc_65536_26	res	3

udata_usb_ctrl_7	udata
_standard_request_len_65536_26	res	1

;--------------------------------------------------------
; global & static initialisations
;--------------------------------------------------------
; I code from now on!
; ; Starting pCode block
S_usb_ctrl__usbc_out	code
_usbc_out:
;	.line	296; src/usb_ctrl.c	void usbc_out(const uint8_t *data, uint8_t len)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x06, POSTDEC1
	MOVFF	r0x07, POSTDEC1
	MOVFF	r0x08, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
;	.line	299; src/usb_ctrl.c	switch (usbc.stage) {
	MOVFF	_usbc, r0x04
	MOVF	r0x04, W
	XORLW	0x01
	BNZ	_00699_DS_
	BRA	_00649_DS_
_00699_DS_:
	MOVF	r0x04, W
	XORLW	0x02
	BZ	_00665_DS_
	MOVF	r0x04, W
	XORLW	0x04
	BNZ	_00703_DS_
	BRA	_00649_DS_
_00703_DS_:
	BRA	_00658_DS_
_00665_DS_:
;	.line	301; src/usb_ctrl.c	for (i = 0; i < len && usbc.out_count < usbc.out_expected; i++) {
	CLRF	r0x04
_00654_DS_:
	MOVF	r0x03, W
	SUBWF	r0x04, W
	BC	_00644_DS_
	MOVFF	(_usbc + 10), r0x05
	BANKSEL	(_usbc + 9)
	MOVF	(_usbc + 9), W, B
	SUBWF	r0x05, W
	BC	_00644_DS_
;	.line	302; src/usb_ctrl.c	usbc.out_buf[usbc.out_count] = data[i];
	CLRF	r0x06
	MOVLW	LOW(_usbc + 16)
	ADDWF	r0x05, F
	MOVLW	HIGH(_usbc + 16)
	ADDWFC	r0x06, F
	MOVF	r0x04, W
	ADDWF	r0x00, W
	MOVWF	r0x07
	CLRF	WREG
	ADDWFC	r0x01, W
	MOVWF	r0x08
	CLRF	WREG
	ADDWFC	r0x02, W
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	CALL	__gptrget1
	MOVWF	r0x07
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, FSR0H
	MOVFF	r0x07, INDF0
;	.line	303; src/usb_ctrl.c	usbc.out_count++;
	MOVFF	(_usbc + 10), r0x05
	INCF	r0x05, F
	MOVF	r0x05, W
	BANKSEL	(_usbc + 10)
	MOVWF	(_usbc + 10), B
;	.line	301; src/usb_ctrl.c	for (i = 0; i < len && usbc.out_count < usbc.out_expected; i++) {
	INCF	r0x04, F
	BRA	_00654_DS_
_00644_DS_:
	BANKSEL	(_usbc + 9)
;	.line	305; src/usb_ctrl.c	if (usbc.out_count >= usbc.out_expected) {
	MOVF	(_usbc + 9), W, B
; removed redundant BANKSEL
	SUBWF	(_usbc + 10), W, B
	BNC	_00658_DS_
;	.line	306; src/usb_ctrl.c	for (i = 0; i < 7u; i++) {
	CLRF	r0x00
_00656_DS_:
;	.line	307; src/usb_ctrl.c	usbc.line_coding[i] = usbc.out_buf[i];
	MOVLW	LOW(_usbc + 23)
	ADDWF	r0x00, W
	MOVWF	r0x01
	CLRF	r0x02
	MOVLW	HIGH(_usbc + 23)
	ADDWFC	r0x02, F
	MOVLW	LOW(_usbc + 16)
	ADDWF	r0x00, W
	MOVWF	r0x03
	CLRF	r0x04
	MOVLW	HIGH(_usbc + 16)
	ADDWFC	r0x04, F
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, FSR0H
	MOVFF	INDF0, r0x03
	MOVFF	r0x01, FSR0L
	MOVFF	r0x02, FSR0H
	MOVFF	r0x03, INDF0
;	.line	306; src/usb_ctrl.c	for (i = 0; i < 7u; i++) {
	INCF	r0x00, F
	MOVLW	0x07
	SUBWF	r0x00, W
	BNC	_00656_DS_
;	.line	309; src/usb_ctrl.c	usbc.line_coding_changed = 1;
	MOVLW	0x01
	BANKSEL	(_usbc + 32)
	MOVWF	(_usbc + 32), B
;	.line	310; src/usb_ctrl.c	status_in();
	CALL	_status_in
;	.line	312; src/usb_ctrl.c	break;
	BRA	_00658_DS_
_00649_DS_:
	BANKSEL	_usbc
;	.line	316; src/usb_ctrl.c	usbc.stage = USBC_IDLE;
	CLRF	_usbc, B
; removed redundant BANKSEL
;	.line	317; src/usb_ctrl.c	usbc.remaining = 0;
	CLRF	(_usbc + 4), B
; removed redundant BANKSEL
	CLRF	(_usbc + 5), B
; removed redundant BANKSEL
;	.line	318; src/usb_ctrl.c	usbc.zlp = 0;
	CLRF	(_usbc + 6), B
_00658_DS_:
;	.line	323; src/usb_ctrl.c	}
	MOVFF	PREINC1, r0x08
	MOVFF	PREINC1, r0x07
	MOVFF	PREINC1, r0x06
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_usb_ctrl__usbc_in_done	code
_usbc_in_done:
;	.line	269; src/usb_ctrl.c	void usbc_in_done(void)
	MOVFF	r0x00, POSTDEC1
;	.line	271; src/usb_ctrl.c	switch (usbc.stage) {
	MOVFF	_usbc, r0x00
	MOVF	r0x00, W
	XORLW	0x01
	BZ	_00598_DS_
	MOVF	r0x00, W
	XORLW	0x03
	BZ	_00605_DS_
	BRA	_00610_DS_
_00598_DS_:
	BANKSEL	(_usbc + 4)
;	.line	273; src/usb_ctrl.c	if (usbc.remaining != 0u) {
	MOVF	(_usbc + 4), W, B
; removed redundant BANKSEL
	IORWF	(_usbc + 5), W, B
	BZ	_00603_DS_
;	.line	274; src/usb_ctrl.c	send_next();
	CALL	_send_next
	BRA	_00610_DS_
_00603_DS_:
	BANKSEL	(_usbc + 6)
;	.line	275; src/usb_ctrl.c	} else if (usbc.zlp) {
	MOVF	(_usbc + 6), W, B
	BZ	_00600_DS_
; removed redundant BANKSEL
;	.line	276; src/usb_ctrl.c	usbc.zlp = 0;
	CLRF	(_usbc + 6), B
; removed redundant BANKSEL
;	.line	277; src/usb_ctrl.c	usbhw_ep0_send(0, 0, usbc.toggle);
	MOVF	(_usbc + 7), W, B
	MOVWF	POSTDEC1
	MOVLW	0x00
	CLRF	POSTDEC1
	CLRF	POSTDEC1
	CLRF	POSTDEC1
	CLRF	POSTDEC1
	CALL	_usbhw_ep0_send
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	278; src/usb_ctrl.c	usbc.toggle ^= 1u;
	MOVLW	0x01
	BANKSEL	(_usbc + 7)
	XORWF	(_usbc + 7), W, B
; #	MOVWF	r0x00
; #	MOVF	r0x00, W
	MOVWF	(_usbc + 7), B
	BRA	_00610_DS_
_00600_DS_:
;	.line	280; src/usb_ctrl.c	usbc.stage = USBC_STATUS_OUT;
	MOVLW	0x04
	BANKSEL	_usbc
	MOVWF	_usbc, B
;	.line	282; src/usb_ctrl.c	break;
	BRA	_00610_DS_
_00605_DS_:
;	.line	284; src/usb_ctrl.c	if (usbc.new_address != 0xFFu) {
	MOVFF	(_usbc + 11), r0x00
	MOVF	r0x00, W
	XORLW	0xff
	BZ	_00607_DS_
;	.line	285; src/usb_ctrl.c	usbc.address = usbc.new_address;
	MOVF	r0x00, W
	BANKSEL	(_usbc + 12)
	MOVWF	(_usbc + 12), B
; removed redundant BANKSEL
;	.line	286; src/usb_ctrl.c	usbc.new_address = 0xFFu;
	SETF	(_usbc + 11), B
;	.line	287; src/usb_ctrl.c	usbhw_set_address(usbc.address);
	MOVWF	POSTDEC1
	CALL	_usbhw_set_address
	MOVF	POSTINC1, F
_00607_DS_:
	BANKSEL	_usbc
;	.line	289; src/usb_ctrl.c	usbc.stage = USBC_IDLE;
	CLRF	_usbc, B
_00610_DS_:
;	.line	294; src/usb_ctrl.c	}
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_usb_ctrl__usbc_setup	code
_usbc_setup:
;	.line	241; src/usb_ctrl.c	void usbc_setup(const uint8_t *pkt)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x06, POSTDEC1
	MOVFF	r0x07, POSTDEC1
	MOVFF	r0x08, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
;	.line	243; src/usb_ctrl.c	bm_request_type = pkt[0];
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
	BANKSEL	_bm_request_type
	MOVWF	_bm_request_type, B
;	.line	244; src/usb_ctrl.c	b_request = pkt[1];
	MOVF	r0x00, W
	ADDLW	0x01
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	CALL	__gptrget1
	BANKSEL	_b_request
	MOVWF	_b_request, B
;	.line	245; src/usb_ctrl.c	w_value = (uint16_t)(pkt[2] | ((uint16_t)pkt[3] << 8));
	MOVF	r0x00, W
	ADDLW	0x02
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	CALL	__gptrget1
	MOVWF	r0x03
	MOVF	r0x00, W
	ADDLW	0x03
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, PRODL
	CALL	__gptrget1
	MOVWF	r0x07
	CLRF	r0x06
	CLRF	r0x08
	MOVF	r0x06, W
	IORWF	r0x03, W
	BANKSEL	_w_value
	MOVWF	_w_value, B
	MOVF	r0x07, W
	IORWF	r0x08, W
; removed redundant BANKSEL
	MOVWF	(_w_value + 1), B
;	.line	246; src/usb_ctrl.c	w_index = (uint16_t)(pkt[4] | ((uint16_t)pkt[5] << 8));
	MOVF	r0x00, W
	ADDLW	0x04
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	CALL	__gptrget1
	MOVWF	r0x03
	MOVF	r0x00, W
	ADDLW	0x05
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, PRODL
	CALL	__gptrget1
	MOVWF	r0x07
	CLRF	r0x06
	CLRF	r0x08
	MOVF	r0x06, W
	IORWF	r0x03, W
	BANKSEL	_w_index
	MOVWF	_w_index, B
	MOVF	r0x07, W
	IORWF	r0x08, W
; removed redundant BANKSEL
	MOVWF	(_w_index + 1), B
;	.line	247; src/usb_ctrl.c	w_length = (uint16_t)(pkt[6] | ((uint16_t)pkt[7] << 8));
	MOVF	r0x00, W
	ADDLW	0x06
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	CALL	__gptrget1
	MOVWF	r0x03
	MOVLW	0x07
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
	CLRF	r0x01
	MOVWF	r0x04
	CLRF	r0x02
	CLRF	r0x05
	MOVF	r0x02, W
	IORWF	r0x03, W
	BANKSEL	_w_length
	MOVWF	_w_length, B
	MOVF	r0x04, W
	IORWF	r0x05, W
; removed redundant BANKSEL
	MOVWF	(_w_length + 1), B
	BANKSEL	_usbc
;	.line	250; src/usb_ctrl.c	usbc.stage = USBC_IDLE;
	CLRF	_usbc, B
; removed redundant BANKSEL
;	.line	251; src/usb_ctrl.c	usbc.remaining = 0;
	CLRF	(_usbc + 4), B
; removed redundant BANKSEL
	CLRF	(_usbc + 5), B
; removed redundant BANKSEL
;	.line	252; src/usb_ctrl.c	usbc.zlp = 0;
	CLRF	(_usbc + 6), B
; removed redundant BANKSEL
;	.line	253; src/usb_ctrl.c	usbc.new_address = 0xFFu;
	SETF	(_usbc + 11), B
	BANKSEL	_b_request
;	.line	254; src/usb_ctrl.c	usbc.request = b_request;
	MOVF	_b_request, W, B
	BANKSEL	(_usbc + 8)
	MOVWF	(_usbc + 8), B
;	.line	256; src/usb_ctrl.c	switch (bm_request_type & 0x60u) {
	MOVFF	_bm_request_type, r0x00
	MOVLW	0x60
	ANDWF	r0x00, F
	MOVF	r0x00, W
	BNZ	_00591_DS_
	MOVF	r0x01, W
	BZ	_00572_DS_
_00591_DS_:
	MOVF	r0x00, W
	XORLW	0x20
	BNZ	_00593_DS_
	MOVF	r0x01, W
	BZ	_00573_DS_
_00593_DS_:
	BRA	_00574_DS_
_00572_DS_:
;	.line	258; src/usb_ctrl.c	standard_request();
	CALL	_standard_request
;	.line	259; src/usb_ctrl.c	break;
	BRA	_00576_DS_
_00573_DS_:
;	.line	261; src/usb_ctrl.c	class_request();
	CALL	_class_request
;	.line	262; src/usb_ctrl.c	break;
	BRA	_00576_DS_
_00574_DS_:
;	.line	264; src/usb_ctrl.c	stall();
	CALL	_stall
_00576_DS_:
;	.line	267; src/usb_ctrl.c	}
	MOVFF	PREINC1, r0x08
	MOVFF	PREINC1, r0x07
	MOVFF	PREINC1, r0x06
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_usb_ctrl__class_request	code
_class_request:
;	.line	200; src/usb_ctrl.c	static void class_request(void)
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
;	.line	203; src/usb_ctrl.c	if ((bm_request_type & 0x1Fu) != 1u || w_index != 0u) {
	MOVFF	_bm_request_type, r0x00
	CLRF	r0x01
	MOVLW	0x1f
	ANDWF	r0x00, F
	MOVF	r0x00, W
	XORLW	0x01
	BNZ	_00557_DS_
	MOVF	r0x01, W
	BZ	_00558_DS_
_00557_DS_:
	BRA	_00494_DS_
_00558_DS_:
	BANKSEL	_w_index
	MOVF	_w_index, W, B
; removed redundant BANKSEL
	IORWF	(_w_index + 1), W, B
	BZ	_00495_DS_
_00494_DS_:
;	.line	204; src/usb_ctrl.c	stall();
	CALL	_stall
;	.line	205; src/usb_ctrl.c	return;
	BRA	_00514_DS_
_00495_DS_:
;	.line	207; src/usb_ctrl.c	switch (b_request) {
	MOVLW	0x20
	BANKSEL	_b_request
	SUBWF	_b_request, W, B
	BTFSS	STATUS, 0
	BRA	_00513_DS_
	MOVLW	0x24
; removed redundant BANKSEL
	SUBWF	_b_request, W, B
	BTFSC	STATUS, 0
	BRA	_00513_DS_
	MOVLW	0xe0
; removed redundant BANKSEL
	ADDWF	_b_request, W, B
	MOVWF	r0x00
	CLRF	PCLATH
	CLRF	PCLATU
	RLCF	r0x00, W
	RLCF	PCLATH, F
	RLCF	WREG, W
	RLCF	PCLATH, F
	ANDLW	0xfc
	ADDLW	LOW(_00561_DS_)
	MOVWF	POSTDEC1
	MOVLW	HIGH(_00561_DS_)
	ADDWFC	PCLATH, F
	MOVLW	UPPER(_00561_DS_)
	ADDWFC	PCLATU, F
	MOVF	PREINC1, W
	MOVWF	PCL
_00561_DS_:
	GOTO	_00497_DS_
	GOTO	_00501_DS_
	GOTO	_00504_DS_
	GOTO	_00508_DS_
_00497_DS_:
;	.line	209; src/usb_ctrl.c	if (!(bm_request_type & 0x80u) && w_length == 7u) {
	MOVFF	_bm_request_type, r0x00
	BTFSC	r0x00, 7
	BRA	_00513_DS_
	BANKSEL	_w_length
	MOVF	_w_length, W, B
	MOVWF	r0x00
; removed redundant BANKSEL
	MOVF	(_w_length + 1), W, B
	MOVWF	r0x01
	MOVF	r0x00, W
	XORLW	0x07
	BNZ	_00563_DS_
	MOVF	r0x01, W
	BZ	_00564_DS_
_00563_DS_:
	BRA	_00513_DS_
_00564_DS_:
;	.line	210; src/usb_ctrl.c	usbc.out_expected = 7;
	MOVLW	0x07
	BANKSEL	(_usbc + 9)
	MOVWF	(_usbc + 9), B
; removed redundant BANKSEL
;	.line	211; src/usb_ctrl.c	usbc.out_count = 0;
	CLRF	(_usbc + 10), B
;	.line	212; src/usb_ctrl.c	usbc.stage = USBC_DATA_OUT;
	MOVLW	0x02
; removed redundant BANKSEL
	MOVWF	_usbc, B
;	.line	213; src/usb_ctrl.c	return; /* the data arrives with usbc_out() */
	BRA	_00514_DS_
_00501_DS_:
;	.line	217; src/usb_ctrl.c	if (bm_request_type & 0x80u) {
	MOVFF	_bm_request_type, r0x00
	BTFSS	r0x00, 7
	BRA	_00513_DS_
;	.line	218; src/usb_ctrl.c	data_in(usbc.line_coding, 7);
	CLRF	POSTDEC1
	MOVLW	0x07
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_usbc + 23)
	MOVWF	POSTDEC1
	MOVLW	LOW(_usbc + 23)
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	219; src/usb_ctrl.c	return;
	BRA	_00514_DS_
_00504_DS_:
;	.line	223; src/usb_ctrl.c	if (!(bm_request_type & 0x80u) && w_length == 0u) {
	MOVFF	_bm_request_type, r0x00
	BTFSC	r0x00, 7
	BRA	_00513_DS_
	BANKSEL	_w_length
	MOVF	_w_length, W, B
; removed redundant BANKSEL
	IORWF	(_w_length + 1), W, B
	BNZ	_00513_DS_
	BANKSEL	_w_value
;	.line	224; src/usb_ctrl.c	usbc.line_state = w_value;
	MOVF	_w_value, W, B
	BANKSEL	(_usbc + 30)
	MOVWF	(_usbc + 30), B
	BANKSEL	(_w_value + 1)
	MOVF	(_w_value + 1), W, B
	BANKSEL	(_usbc + 31)
	MOVWF	(_usbc + 31), B
;	.line	225; src/usb_ctrl.c	status_in();
	CALL	_status_in
;	.line	226; src/usb_ctrl.c	return;
	BRA	_00514_DS_
_00508_DS_:
;	.line	230; src/usb_ctrl.c	if (!(bm_request_type & 0x80u) && w_length == 0u) {
	MOVFF	_bm_request_type, r0x00
	BTFSC	r0x00, 7
	BRA	_00513_DS_
	BANKSEL	_w_length
	MOVF	_w_length, W, B
; removed redundant BANKSEL
	IORWF	(_w_length + 1), W, B
	BNZ	_00513_DS_
;	.line	231; src/usb_ctrl.c	status_in();
	CALL	_status_in
;	.line	232; src/usb_ctrl.c	return;
	BRA	_00514_DS_
_00513_DS_:
;	.line	238; src/usb_ctrl.c	stall();
	CALL	_stall
_00514_DS_:
;	.line	239; src/usb_ctrl.c	}
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_usb_ctrl__standard_request	code
_standard_request:
;	.line	78; src/usb_ctrl.c	static void standard_request(void)
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
;	.line	80; src/usb_ctrl.c	uint8_t recipient = (uint8_t)(bm_request_type & 0x1Fu);
	MOVFF	_bm_request_type, r0x00
	MOVLW	0x1f
	ANDWF	r0x00, F
	BANKSEL	_w_index
;	.line	81; src/usb_ctrl.c	uint8_t ep = (uint8_t)(w_index & 0xFFu);
	MOVF	_w_index, W, B
	MOVWF	r0x01
	BANKSEL	_b_request
;	.line	85; src/usb_ctrl.c	switch (b_request) {
	MOVF	_b_request, W, B
	BZ	_00191_DS_
_00446_DS_:
	BANKSEL	_b_request
	MOVF	_b_request, W, B
	XORLW	0x01
	BNZ	_00448_DS_
	BRA	_00209_DS_
_00448_DS_:
	BANKSEL	_b_request
	MOVF	_b_request, W, B
	XORLW	0x03
	BNZ	_00450_DS_
	BRA	_00209_DS_
_00450_DS_:
	BANKSEL	_b_request
	MOVF	_b_request, W, B
	XORLW	0x05
	BNZ	_00452_DS_
	BRA	_00219_DS_
_00452_DS_:
	BANKSEL	_b_request
	MOVF	_b_request, W, B
	XORLW	0x06
	BNZ	_00454_DS_
	BRA	_00224_DS_
_00454_DS_:
	BANKSEL	_b_request
	MOVF	_b_request, W, B
	XORLW	0x08
	BNZ	_00456_DS_
	BRA	_00236_DS_
_00456_DS_:
	BANKSEL	_b_request
	MOVF	_b_request, W, B
	XORLW	0x09
	BNZ	_00458_DS_
	BRA	_00240_DS_
_00458_DS_:
	BANKSEL	_b_request
	MOVF	_b_request, W, B
	XORLW	0x0a
	BNZ	_00460_DS_
	BRA	_00244_DS_
_00460_DS_:
	BANKSEL	_b_request
	MOVF	_b_request, W, B
	XORLW	0x0b
	BNZ	_00462_DS_
	BRA	_00250_DS_
_00462_DS_:
	BRA	_00257_DS_
_00191_DS_:
;	.line	87; src/usb_ctrl.c	if (!(bm_request_type & 0x80u) || w_length == 0u) {
	MOVFF	_bm_request_type, r0x02
	BTFSS	r0x02, 7
	BRA	_00257_DS_
	BANKSEL	_w_length
	MOVF	_w_length, W, B
; removed redundant BANKSEL
	IORWF	(_w_length + 1), W, B
	BTFSC	STATUS, 2
	BRA	_00257_DS_
	BANKSEL	(_usbc + 14)
;	.line	90; src/usb_ctrl.c	usbc.reply[0] = 0;
	CLRF	(_usbc + 14), B
; removed redundant BANKSEL
;	.line	91; src/usb_ctrl.c	usbc.reply[1] = 0;
	CLRF	(_usbc + 15), B
;	.line	92; src/usb_ctrl.c	if (recipient == 0u) {              /* device: bus powered, no wake-up */
	MOVF	r0x00, W
	BNZ	_00196_DS_
;	.line	93; src/usb_ctrl.c	data_in(usbc.reply, 2);
	CLRF	POSTDEC1
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_usbc + 14)
	MOVWF	POSTDEC1
	MOVLW	LOW(_usbc + 14)
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	94; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00196_DS_:
;	.line	96; src/usb_ctrl.c	if (recipient == 1u && usbc.configuration != 0u && ep < USB_NUM_INTERFACES) {
	MOVF	r0x00, W
	XORLW	0x01
	BNZ	_00198_DS_
_00465_DS_:
	BANKSEL	(_usbc + 13)
	MOVF	(_usbc + 13), W, B
	BZ	_00198_DS_
	MOVLW	0x02
	SUBWF	r0x01, W
	BC	_00198_DS_
;	.line	97; src/usb_ctrl.c	data_in(usbc.reply, 2);
	CLRF	POSTDEC1
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_usbc + 14)
	MOVWF	POSTDEC1
	MOVLW	LOW(_usbc + 14)
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	98; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00198_DS_:
;	.line	100; src/usb_ctrl.c	if (recipient == 2u) {
	MOVF	r0x00, W
	XORLW	0x02
	BZ	_00468_DS_
	BRA	_00257_DS_
_00468_DS_:
;	.line	101; src/usb_ctrl.c	if ((ep & 0x7Fu) == 0u) {
	MOVF	r0x01, W
	ANDLW	0x7f
	BNZ	_00202_DS_
;	.line	102; src/usb_ctrl.c	data_in(usbc.reply, 2);
	CLRF	POSTDEC1
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_usbc + 14)
	MOVWF	POSTDEC1
	MOVLW	LOW(_usbc + 14)
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	103; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00202_DS_:
	BANKSEL	(_usbc + 13)
;	.line	105; src/usb_ctrl.c	if (usbc.configuration != 0u && valid_endpoint(ep)) {
	MOVF	(_usbc + 13), W, B
	BTFSC	STATUS, 2
	BRA	_00257_DS_
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	CALL	_valid_endpoint
	MOVWF	r0x02
	MOVF	POSTINC1, F
	MOVF	r0x02, W
	BTFSC	STATUS, 2
	BRA	_00257_DS_
;	.line	106; src/usb_ctrl.c	usbc.reply[0] = usbhw_ep_halted(ep);
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	CALL	_usbhw_ep_halted
	MOVF	POSTINC1, F
	BANKSEL	(_usbc + 14)
	MOVWF	(_usbc + 14), B
;	.line	107; src/usb_ctrl.c	data_in(usbc.reply, 2);
	CLRF	POSTDEC1
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_usbc + 14)
	MOVWF	POSTDEC1
	MOVLW	LOW(_usbc + 14)
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	108; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00209_DS_:
;	.line	116; src/usb_ctrl.c	if (recipient == 2u && w_value == 0u && usbc.configuration != 0u && valid_endpoint(ep)) {
	CLRF	r0x02
	MOVF	r0x00, W
	XORLW	0x02
	BNZ	_00471_DS_
	INCF	r0x02, F
_00471_DS_:
	MOVF	r0x02, W
	BZ	_00211_DS_
	BANKSEL	_w_value
	MOVF	_w_value, W, B
; removed redundant BANKSEL
	IORWF	(_w_value + 1), W, B
	BNZ	_00211_DS_
	BANKSEL	(_usbc + 13)
	MOVF	(_usbc + 13), W, B
	BZ	_00211_DS_
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	CALL	_valid_endpoint
	MOVWF	r0x03
	MOVF	POSTINC1, F
	MOVF	r0x03, W
	BZ	_00211_DS_
;	.line	117; src/usb_ctrl.c	usbhw_ep_set_halt(ep, (uint8_t)(b_request == USB_REQ_SET_FEATURE));
	CLRF	r0x03
	BANKSEL	_b_request
	MOVF	_b_request, W, B
	XORLW	0x03
	BNZ	_00473_DS_
	INCF	r0x03, F
_00473_DS_:
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	CALL	_usbhw_ep_set_halt
	MOVF	POSTINC1, F
	MOVF	POSTINC1, F
;	.line	118; src/usb_ctrl.c	status_in();
	CALL	_status_in
;	.line	119; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00211_DS_:
;	.line	121; src/usb_ctrl.c	if (recipient == 2u && w_value == 0u && (ep & 0x7Fu) == 0u) {
	MOVF	r0x02, W
	BTFSC	STATUS, 2
	BRA	_00257_DS_
	BANKSEL	_w_value
	MOVF	_w_value, W, B
; removed redundant BANKSEL
	IORWF	(_w_value + 1), W, B
	BTFSS	STATUS, 2
	BRA	_00257_DS_
	MOVF	r0x01, W
	ANDLW	0x7f
	BTFSS	STATUS, 2
	BRA	_00257_DS_
;	.line	122; src/usb_ctrl.c	status_in(); /* endpoint 0 halt: nothing to do */
	CALL	_status_in
;	.line	123; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00219_DS_:
;	.line	128; src/usb_ctrl.c	if (recipient == 0u && w_value < 128u && w_length == 0u) {
	MOVF	r0x00, W
	BTFSS	STATUS, 2
	BRA	_00257_DS_
	BANKSEL	_w_value
	MOVF	_w_value, W, B
	MOVWF	r0x01
; removed redundant BANKSEL
	MOVF	(_w_value + 1), W, B
	MOVWF	r0x02
	MOVLW	0x00
	SUBWF	r0x02, W
	BNZ	_00475_DS_
	MOVLW	0x80
	SUBWF	r0x01, W
_00475_DS_:
	BTFSC	STATUS, 0
	BRA	_00257_DS_
	BANKSEL	_w_length
	MOVF	_w_length, W, B
; removed redundant BANKSEL
	IORWF	(_w_length + 1), W, B
	BTFSS	STATUS, 2
	BRA	_00257_DS_
; #	MOVF	_w_value, W, B
; #	MOVWF	r0x01
; #	MOVF	r0x01, W
	BANKSEL	_w_value
;	.line	129; src/usb_ctrl.c	usbc.new_address = (uint8_t)w_value;
	MOVF	_w_value, W, B
	BANKSEL	(_usbc + 11)
	MOVWF	(_usbc + 11), B
;	.line	130; src/usb_ctrl.c	status_in();
	CALL	_status_in
;	.line	131; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00224_DS_:
;	.line	136; src/usb_ctrl.c	if (!(bm_request_type & 0x80u)) {
	MOVFF	_bm_request_type, r0x01
	BTFSS	r0x01, 7
	BRA	_00257_DS_
	BANKSEL	(_w_value + 1)
;	.line	139; src/usb_ctrl.c	switch ((uint8_t)(w_value >> 8)) {
	MOVF	(_w_value + 1), W, B
	MOVWF	r0x01
	MOVLW	0x01
	SUBWF	r0x01, W
	BTFSS	STATUS, 0
	BRA	_00257_DS_
	MOVLW	0x04
	SUBWF	r0x01, W
	BTFSC	STATUS, 0
	BRA	_00257_DS_
	DECF	r0x01, F
	CLRF	PCLATH
	CLRF	PCLATU
	RLCF	r0x01, W
	RLCF	PCLATH, F
	RLCF	WREG, W
	RLCF	PCLATH, F
	ANDLW	0xfc
	ADDLW	LOW(_00479_DS_)
	MOVWF	POSTDEC1
	MOVLW	HIGH(_00479_DS_)
	ADDWFC	PCLATH, F
	MOVLW	UPPER(_00479_DS_)
	ADDWFC	PCLATU, F
	MOVF	PREINC1, W
	MOVWF	PCL
_00479_DS_:
	GOTO	_00227_DS_
	GOTO	_00228_DS_
	GOTO	_00231_DS_
_00227_DS_:
;	.line	141; src/usb_ctrl.c	data_in(usb_device_desc, sizeof(usb_device_desc));
	CLRF	POSTDEC1
	MOVLW	0x12
	MOVWF	POSTDEC1
	MOVLW	UPPER(_usb_device_desc)
	MOVWF	POSTDEC1
	MOVLW	HIGH(_usb_device_desc)
	MOVWF	POSTDEC1
	MOVLW	LOW(_usb_device_desc)
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	142; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00228_DS_:
;	.line	144; src/usb_ctrl.c	if ((w_value & 0xFFu) == 0u) {
	MOVFF	_w_value, r0x01
	MOVFF	(_w_value + 1), r0x02
	MOVF	r0x01, W
	BTFSS	STATUS, 2
	BRA	_00257_DS_
;	.line	145; src/usb_ctrl.c	data_in(usb_config_desc, USB_CONFIG_DESC_SIZE);
	CLRF	POSTDEC1
	MOVLW	0x43
	MOVWF	POSTDEC1
	MOVLW	UPPER(_usb_config_desc)
	MOVWF	POSTDEC1
	MOVLW	HIGH(_usb_config_desc)
	MOVWF	POSTDEC1
	MOVLW	LOW(_usb_config_desc)
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	146; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00231_DS_:
	BANKSEL	_w_value
;	.line	150; src/usb_ctrl.c	if (usb_string_desc((uint8_t)(w_value & 0xFFu), &desc, &len)) {
	MOVF	_w_value, W, B
	MOVWF	r0x01
	MOVLW	0x80
; #	MOVWF	r0x07
; #	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_standard_request_len_65536_26)
	MOVWF	POSTDEC1
	MOVLW	LOW(_standard_request_len_65536_26)
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_standard_request_desc_65536_26)
	MOVWF	POSTDEC1
	MOVLW	LOW(_standard_request_desc_65536_26)
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	CALL	_usb_string_desc
	MOVWF	r0x01
	MOVLW	0x07
	ADDWF	FSR1L, F
	MOVF	r0x01, W
	BTFSC	STATUS, 2
	BRA	_00257_DS_
;	.line	151; src/usb_ctrl.c	data_in(desc, len);
	MOVFF	_standard_request_len_65536_26, r0x01
	CLRF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	BANKSEL	(_standard_request_desc_65536_26 + 2)
	MOVF	(_standard_request_desc_65536_26 + 2), W, B
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	(_standard_request_desc_65536_26 + 1), W, B
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	_standard_request_desc_65536_26, W, B
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	152; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00236_DS_:
;	.line	161; src/usb_ctrl.c	if ((bm_request_type & 0x80u) && recipient == 0u) {
	MOVFF	_bm_request_type, r0x01
	BTFSS	r0x01, 7
	BRA	_00257_DS_
	MOVF	r0x00, W
	BTFSS	STATUS, 2
	BRA	_00257_DS_
;	.line	162; src/usb_ctrl.c	usbc.reply[0] = usbc.configuration;
	MOVFF	(_usbc + 13), r0x01
	MOVF	r0x01, W
	BANKSEL	(_usbc + 14)
	MOVWF	(_usbc + 14), B
;	.line	163; src/usb_ctrl.c	data_in(usbc.reply, 1);
	CLRF	POSTDEC1
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_usbc + 14)
	MOVWF	POSTDEC1
	MOVLW	LOW(_usbc + 14)
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	164; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00240_DS_:
;	.line	169; src/usb_ctrl.c	if (recipient == 0u && w_value <= 1u) {
	MOVF	r0x00, W
	BTFSS	STATUS, 2
	BRA	_00257_DS_
	BANKSEL	_w_value
	MOVF	_w_value, W, B
	MOVWF	r0x01
; removed redundant BANKSEL
	MOVF	(_w_value + 1), W, B
	MOVWF	r0x02
	MOVLW	0x00
	SUBWF	r0x02, W
	BNZ	_00482_DS_
	MOVLW	0x02
	SUBWF	r0x01, W
_00482_DS_:
	BTFSC	STATUS, 0
	BRA	_00257_DS_
; #	MOVF	_w_value, W, B
; #	MOVWF	r0x01
; #	MOVF	r0x01, W
	BANKSEL	_w_value
;	.line	170; src/usb_ctrl.c	usbc.configuration = (uint8_t)w_value;
	MOVF	_w_value, W, B
	BANKSEL	(_usbc + 13)
	MOVWF	(_usbc + 13), B
;	.line	171; src/usb_ctrl.c	usbhw_configure(usbc.configuration);
	MOVWF	POSTDEC1
	CALL	_usbhw_configure
	MOVF	POSTINC1, F
;	.line	172; src/usb_ctrl.c	status_in();
	CALL	_status_in
;	.line	173; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00244_DS_:
;	.line	178; src/usb_ctrl.c	if ((bm_request_type & 0x80u) && recipient == 1u && usbc.configuration != 0u &&
	MOVFF	_bm_request_type, r0x01
	BTFSS	r0x01, 7
	BRA	_00257_DS_
	MOVF	r0x00, W
	XORLW	0x01
	BZ	_00485_DS_
	BRA	_00257_DS_
_00485_DS_:
	BANKSEL	(_usbc + 13)
	MOVF	(_usbc + 13), W, B
	BZ	_00257_DS_
	BANKSEL	_w_index
;	.line	179; src/usb_ctrl.c	w_index < USB_NUM_INTERFACES) {
	MOVF	_w_index, W, B
	MOVWF	r0x01
; removed redundant BANKSEL
	MOVF	(_w_index + 1), W, B
	MOVWF	r0x02
	MOVLW	0x00
	SUBWF	r0x02, W
	BNZ	_00486_DS_
	MOVLW	0x02
	SUBWF	r0x01, W
_00486_DS_:
	BC	_00257_DS_
	BANKSEL	(_usbc + 14)
;	.line	180; src/usb_ctrl.c	usbc.reply[0] = 0; /* only alternate setting 0 */
	CLRF	(_usbc + 14), B
;	.line	181; src/usb_ctrl.c	data_in(usbc.reply, 1);
	CLRF	POSTDEC1
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_usbc + 14)
	MOVWF	POSTDEC1
	MOVLW	LOW(_usbc + 14)
	MOVWF	POSTDEC1
	CALL	_data_in
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	182; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00250_DS_:
;	.line	187; src/usb_ctrl.c	if (recipient == 1u && usbc.configuration != 0u && w_index < USB_NUM_INTERFACES &&
	MOVF	r0x00, W
	XORLW	0x01
	BNZ	_00257_DS_
_00488_DS_:
	BANKSEL	(_usbc + 13)
	MOVF	(_usbc + 13), W, B
	BZ	_00257_DS_
	BANKSEL	_w_index
	MOVF	_w_index, W, B
	MOVWF	r0x00
; removed redundant BANKSEL
	MOVF	(_w_index + 1), W, B
	MOVWF	r0x01
	MOVLW	0x00
	SUBWF	r0x01, W
	BNZ	_00489_DS_
	MOVLW	0x02
	SUBWF	r0x00, W
_00489_DS_:
	BC	_00257_DS_
	BANKSEL	_w_value
;	.line	188; src/usb_ctrl.c	w_value == 0u) {
	MOVF	_w_value, W, B
; removed redundant BANKSEL
	IORWF	(_w_value + 1), W, B
	BNZ	_00257_DS_
;	.line	189; src/usb_ctrl.c	status_in();
	CALL	_status_in
;	.line	190; src/usb_ctrl.c	return;
	BRA	_00258_DS_
_00257_DS_:
;	.line	197; src/usb_ctrl.c	stall();
	CALL	_stall
_00258_DS_:
;	.line	198; src/usb_ctrl.c	}
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_usb_ctrl__usbc_reset	code
_usbc_reset:
	BANKSEL	_usbc
;	.line	60; src/usb_ctrl.c	usbc.stage = USBC_IDLE;
	CLRF	_usbc, B
; removed redundant BANKSEL
;	.line	61; src/usb_ctrl.c	usbc.remaining = 0;
	CLRF	(_usbc + 4), B
; removed redundant BANKSEL
	CLRF	(_usbc + 5), B
; removed redundant BANKSEL
;	.line	62; src/usb_ctrl.c	usbc.zlp = 0;
	CLRF	(_usbc + 6), B
; removed redundant BANKSEL
;	.line	63; src/usb_ctrl.c	usbc.new_address = 0xFFu;
	SETF	(_usbc + 11), B
; removed redundant BANKSEL
;	.line	64; src/usb_ctrl.c	usbc.address = 0;
	CLRF	(_usbc + 12), B
; removed redundant BANKSEL
;	.line	65; src/usb_ctrl.c	usbc.configuration = 0;
	CLRF	(_usbc + 13), B
; removed redundant BANKSEL
;	.line	66; src/usb_ctrl.c	usbc.line_state = 0;
	CLRF	(_usbc + 30), B
; removed redundant BANKSEL
	CLRF	(_usbc + 31), B
; removed redundant BANKSEL
;	.line	67; src/usb_ctrl.c	usbc.line_coding_changed = 0;
	CLRF	(_usbc + 32), B
; removed redundant BANKSEL
;	.line	69; src/usb_ctrl.c	usbc.line_coding[0] = 0x00;
	CLRF	(_usbc + 23), B
;	.line	70; src/usb_ctrl.c	usbc.line_coding[1] = 0xC2;
	MOVLW	0xc2
; removed redundant BANKSEL
	MOVWF	(_usbc + 24), B
;	.line	71; src/usb_ctrl.c	usbc.line_coding[2] = 0x01;
	MOVLW	0x01
; removed redundant BANKSEL
	MOVWF	(_usbc + 25), B
; removed redundant BANKSEL
;	.line	72; src/usb_ctrl.c	usbc.line_coding[3] = 0x00;
	CLRF	(_usbc + 26), B
; removed redundant BANKSEL
;	.line	73; src/usb_ctrl.c	usbc.line_coding[4] = 0;
	CLRF	(_usbc + 27), B
; removed redundant BANKSEL
;	.line	74; src/usb_ctrl.c	usbc.line_coding[5] = 0;
	CLRF	(_usbc + 28), B
;	.line	75; src/usb_ctrl.c	usbc.line_coding[6] = 8;
	MOVLW	0x08
; removed redundant BANKSEL
	MOVWF	(_usbc + 29), B
;	.line	76; src/usb_ctrl.c	}
	RETURN	

; ; Starting pCode block
S_usb_ctrl__valid_endpoint	code
_valid_endpoint:
;	.line	53; src/usb_ctrl.c	static uint8_t valid_endpoint(uint8_t ep)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
;	.line	55; src/usb_ctrl.c	return (uint8_t)(ep == USB_CDC_NOTIFY_EP || ep == USB_CDC_OUT_EP || ep == USB_CDC_IN_EP);
	MOVF	r0x00, W
	XORLW	0x81
	BZ	_00159_DS_
	MOVF	r0x00, W
	XORLW	0x02
	BZ	_00159_DS_
	MOVF	r0x00, W
	XORLW	0x82
	BZ	_00159_DS_
	CLRF	r0x00
	BRA	_00160_DS_
_00159_DS_:
	MOVLW	0x01
	MOVWF	r0x00
_00160_DS_:
	MOVF	r0x00, W
;	.line	56; src/usb_ctrl.c	}
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_usb_ctrl__data_in	code
_data_in:
;	.line	40; src/usb_ctrl.c	static void data_in(const uint8_t *src, uint16_t avail)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
	MOVLW	0x06
	MOVFF	PLUSW2, r0x04
	BANKSEL	(_w_length + 1)
;	.line	42; src/usb_ctrl.c	uint16_t n = avail < w_length ? avail : w_length;
	MOVF	(_w_length + 1), W, B
	SUBWF	r0x04, W
	BNZ	_00149_DS_
; removed redundant BANKSEL
	MOVF	_w_length, W, B
	SUBWF	r0x03, W
_00149_DS_:
	BNC	_00131_DS_
	MOVFF	_w_length, r0x03
	MOVFF	(_w_length + 1), r0x04
_00131_DS_:
;	.line	43; src/usb_ctrl.c	usbc.src = src;
	MOVF	r0x00, W
	BANKSEL	(_usbc + 1)
	MOVWF	(_usbc + 1), B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_usbc + 2), B
	MOVF	r0x02, W
; removed redundant BANKSEL
	MOVWF	(_usbc + 3), B
;	.line	44; src/usb_ctrl.c	usbc.remaining = n;
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_usbc + 4), B
	MOVF	r0x04, W
; removed redundant BANKSEL
	MOVWF	(_usbc + 5), B
	BANKSEL	(_w_length + 1)
;	.line	47; src/usb_ctrl.c	usbc.zlp = (uint8_t)(n < w_length && (n % USB_EP0_SIZE) == 0u && n != 0u);
	MOVF	(_w_length + 1), W, B
	SUBWF	r0x04, W
	BNZ	_00150_DS_
; removed redundant BANKSEL
	MOVF	_w_length, W, B
	SUBWF	r0x03, W
_00150_DS_:
	BC	_00132_DS_
; #	MOVF	r0x03, W
; #	MOVWF	r0x00
; #	MOVF	r0x00, W
	MOVF	r0x03, W
	MOVWF	r0x00
	ANDLW	0x07
	BNZ	_00132_DS_
	MOVF	r0x03, W
	IORWF	r0x04, W
	BNZ	_00133_DS_
_00132_DS_:
	CLRF	r0x00
	BRA	_00134_DS_
_00133_DS_:
	MOVLW	0x01
	MOVWF	r0x00
_00134_DS_:
	MOVF	r0x00, W
	BANKSEL	(_usbc + 6)
	MOVWF	(_usbc + 6), B
; #	MOVLW	0x01
; #	MOVWF	(_usbc + 7), B
; #	MOVLW	0x01
;	.line	48; src/usb_ctrl.c	usbc.toggle = 1;
	MOVLW	0x01
; removed redundant BANKSEL
;	.line	49; src/usb_ctrl.c	usbc.stage = USBC_DATA_IN;
	MOVWF	(_usbc + 7), B
; removed redundant BANKSEL
	MOVWF	_usbc, B
;	.line	50; src/usb_ctrl.c	send_next();
	CALL	_send_next
;	.line	51; src/usb_ctrl.c	}
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_usb_ctrl__send_next	code
_send_next:
;	.line	27; src/usb_ctrl.c	static void send_next(void)
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
;	.line	29; src/usb_ctrl.c	uint8_t n = USB_EP0_SIZE;
	MOVLW	0x08
	MOVWF	r0x00
;	.line	30; src/usb_ctrl.c	if (usbc.remaining < n) {
	MOVFF	(_usbc + 4), r0x01
	MOVFF	(_usbc + 5), r0x02
	MOVLW	0x00
	SUBWF	r0x02, W
	BNZ	_00123_DS_
	MOVLW	0x08
	SUBWF	r0x01, W
_00123_DS_:
	BC	_00116_DS_
;	.line	31; src/usb_ctrl.c	n = (uint8_t)usbc.remaining;
	MOVF	r0x01, W
	MOVWF	r0x00
_00116_DS_:
	BANKSEL	(_usbc + 7)
;	.line	33; src/usb_ctrl.c	usbhw_ep0_send(usbc.src, n, usbc.toggle);
	MOVF	(_usbc + 7), W, B
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	(_usbc + 3), W, B
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	(_usbc + 2), W, B
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	(_usbc + 1), W, B
	MOVWF	POSTDEC1
	CALL	_usbhw_ep0_send
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	34; src/usb_ctrl.c	usbc.src += n;
	MOVF	r0x00, W
	BANKSEL	(_usbc + 1)
	ADDWF	(_usbc + 1), W, B
	MOVWF	r0x01
	CLRF	WREG
; removed redundant BANKSEL
	ADDWFC	(_usbc + 2), W, B
	MOVWF	r0x02
	CLRF	WREG
; removed redundant BANKSEL
	ADDWFC	(_usbc + 3), W, B
	MOVWF	r0x03
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_usbc + 1), B
	MOVF	r0x02, W
; removed redundant BANKSEL
	MOVWF	(_usbc + 2), B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_usbc + 3), B
;	.line	35; src/usb_ctrl.c	usbc.remaining = (uint16_t)(usbc.remaining - n);
	CLRF	r0x01
; removed redundant BANKSEL
	MOVF	(_usbc + 4), W, B
	MOVWF	r0x02
; removed redundant BANKSEL
	MOVF	(_usbc + 5), W, B
	MOVWF	r0x03
	MOVF	r0x00, W
	SUBWF	r0x02, F
	MOVF	r0x01, W
	SUBWFB	r0x03, F
	MOVF	r0x02, W
; removed redundant BANKSEL
	MOVWF	(_usbc + 4), B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_usbc + 5), B
;	.line	36; src/usb_ctrl.c	usbc.toggle ^= 1u;
	MOVLW	0x01
; removed redundant BANKSEL
	XORWF	(_usbc + 7), W, B
; #	MOVWF	r0x00
; #	MOVF	r0x00, W
	MOVWF	(_usbc + 7), B
;	.line	37; src/usb_ctrl.c	}
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_usb_ctrl__status_in	code
_status_in:
;	.line	23; src/usb_ctrl.c	usbc.stage = USBC_STATUS_IN;
	MOVLW	0x03
	BANKSEL	_usbc
	MOVWF	_usbc, B
;	.line	24; src/usb_ctrl.c	usbhw_ep0_send(0, 0, 1);
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVLW	0x00
	CLRF	POSTDEC1
	CLRF	POSTDEC1
	CLRF	POSTDEC1
	CLRF	POSTDEC1
	CALL	_usbhw_ep0_send
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	25; src/usb_ctrl.c	}
	RETURN	

; ; Starting pCode block
S_usb_ctrl__stall	code
_stall:
;	.line	17; src/usb_ctrl.c	usbc.stage = USBC_STALLED;
	MOVLW	0x05
	BANKSEL	_usbc
	MOVWF	_usbc, B
;	.line	18; src/usb_ctrl.c	usbhw_ep0_stall();
	CALL	_usbhw_ep0_stall
;	.line	19; src/usb_ctrl.c	}
	RETURN	



; Statistics:
; code size:	 2600 (0x0a28) bytes ( 1.98%)
;           	 1300 (0x0514) words
; udata size:	   45 (0x002d) bytes ( 2.51%)
; access size:	    9 (0x0009) bytes


	end
