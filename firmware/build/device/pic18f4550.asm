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
	global	_SPPCFGbits
	global	_SPPEPSbits
	global	_SPPCONbits
	global	_UFRMLbits
	global	_UFRMHbits
	global	_UIRbits
	global	_UIEbits
	global	_UEIRbits
	global	_UEIEbits
	global	_USTATbits
	global	_UCONbits
	global	_UADDRbits
	global	_UCFGbits
	global	_UEP0bits
	global	_UEP1bits
	global	_UEP2bits
	global	_UEP3bits
	global	_UEP4bits
	global	_UEP5bits
	global	_UEP6bits
	global	_UEP7bits
	global	_UEP8bits
	global	_UEP9bits
	global	_UEP10bits
	global	_UEP11bits
	global	_UEP12bits
	global	_UEP13bits
	global	_UEP14bits
	global	_UEP15bits
	global	_PORTAbits
	global	_PORTBbits
	global	_PORTCbits
	global	_PORTDbits
	global	_PORTEbits
	global	_LATAbits
	global	_LATBbits
	global	_LATCbits
	global	_LATDbits
	global	_LATEbits
	global	_DDRAbits
	global	_TRISAbits
	global	_DDRBbits
	global	_TRISBbits
	global	_DDRCbits
	global	_TRISCbits
	global	_DDRDbits
	global	_TRISDbits
	global	_DDREbits
	global	_TRISEbits
	global	_OSCTUNEbits
	global	_PIE1bits
	global	_PIR1bits
	global	_IPR1bits
	global	_PIE2bits
	global	_PIR2bits
	global	_IPR2bits
	global	_EECON1bits
	global	_RCSTAbits
	global	_TXSTAbits
	global	_T3CONbits
	global	_CMCONbits
	global	_CVRCONbits
	global	_CCP1ASbits
	global	_ECCP1ASbits
	global	_CCP1DELbits
	global	_ECCP1DELbits
	global	_BAUDCONbits
	global	_BAUDCTLbits
	global	_CCP2CONbits
	global	_CCP1CONbits
	global	_ECCP1CONbits
	global	_ADCON2bits
	global	_ADCON1bits
	global	_ADCON0bits
	global	_SSPCON2bits
	global	_SSPCON1bits
	global	_SSPSTATbits
	global	_T2CONbits
	global	_T1CONbits
	global	_RCONbits
	global	_WDTCONbits
	global	_HLVDCONbits
	global	_LVDCONbits
	global	_OSCCONbits
	global	_T0CONbits
	global	_STATUSbits
	global	_INTCON3bits
	global	_INTCON2bits
	global	_INTCONbits
	global	_STKPTRbits
	global	_SPPDATA
	global	_SPPCFG
	global	_SPPEPS
	global	_SPPCON
	global	_UFRM
	global	_UFRML
	global	_UFRMH
	global	_UIR
	global	_UIE
	global	_UEIR
	global	_UEIE
	global	_USTAT
	global	_UCON
	global	_UADDR
	global	_UCFG
	global	_UEP0
	global	_UEP1
	global	_UEP2
	global	_UEP3
	global	_UEP4
	global	_UEP5
	global	_UEP6
	global	_UEP7
	global	_UEP8
	global	_UEP9
	global	_UEP10
	global	_UEP11
	global	_UEP12
	global	_UEP13
	global	_UEP14
	global	_UEP15
	global	_PORTA
	global	_PORTB
	global	_PORTC
	global	_PORTD
	global	_PORTE
	global	_LATA
	global	_LATB
	global	_LATC
	global	_LATD
	global	_LATE
	global	_DDRA
	global	_TRISA
	global	_DDRB
	global	_TRISB
	global	_DDRC
	global	_TRISC
	global	_DDRD
	global	_TRISD
	global	_DDRE
	global	_TRISE
	global	_OSCTUNE
	global	_PIE1
	global	_PIR1
	global	_IPR1
	global	_PIE2
	global	_PIR2
	global	_IPR2
	global	_EECON1
	global	_EECON2
	global	_EEDATA
	global	_EEADR
	global	_RCSTA
	global	_TXSTA
	global	_TXREG
	global	_RCREG
	global	_SPBRG
	global	_SPBRGH
	global	_T3CON
	global	_TMR3
	global	_TMR3L
	global	_TMR3H
	global	_CMCON
	global	_CVRCON
	global	_CCP1AS
	global	_ECCP1AS
	global	_CCP1DEL
	global	_ECCP1DEL
	global	_BAUDCON
	global	_BAUDCTL
	global	_CCP2CON
	global	_CCPR2
	global	_CCPR2L
	global	_CCPR2H
	global	_CCP1CON
	global	_ECCP1CON
	global	_CCPR1
	global	_CCPR1L
	global	_CCPR1H
	global	_ADCON2
	global	_ADCON1
	global	_ADCON0
	global	_ADRES
	global	_ADRESL
	global	_ADRESH
	global	_SSPCON2
	global	_SSPCON1
	global	_SSPSTAT
	global	_SSPADD
	global	_SSPBUF
	global	_T2CON
	global	_PR2
	global	_TMR2
	global	_T1CON
	global	_TMR1
	global	_TMR1L
	global	_TMR1H
	global	_RCON
	global	_WDTCON
	global	_HLVDCON
	global	_LVDCON
	global	_OSCCON
	global	_T0CON
	global	_TMR0
	global	_TMR0L
	global	_TMR0H
	global	_STATUS
	global	_FSR2L
	global	_FSR2H
	global	_PLUSW2
	global	_PREINC2
	global	_POSTDEC2
	global	_POSTINC2
	global	_INDF2
	global	_BSR
	global	_FSR1L
	global	_FSR1H
	global	_PLUSW1
	global	_PREINC1
	global	_POSTDEC1
	global	_POSTINC1
	global	_INDF1
	global	_WREG
	global	_FSR0L
	global	_FSR0H
	global	_PLUSW0
	global	_PREINC0
	global	_POSTDEC0
	global	_POSTINC0
	global	_INDF0
	global	_INTCON3
	global	_INTCON2
	global	_INTCON
	global	_PROD
	global	_PRODL
	global	_PRODH
	global	_TABLAT
	global	_TBLPTR
	global	_TBLPTRL
	global	_TBLPTRH
	global	_TBLPTRU
	global	_PC
	global	_PCL
	global	_PCLATH
	global	_PCLATU
	global	_STKPTR
	global	_TOS
	global	_TOSL
	global	_TOSH
	global	_TOSU
	global	___eeprom_gptrget1
	global	___eeprom_gptrput1
	global	___eeprom_gptrget2
	global	___eeprom_gptrput2
	global	___eeprom_gptrget3
	global	___eeprom_gptrput3
	global	___eeprom_gptrget4
	global	___eeprom_gptrput4


ustat_pic18f4550_00	udata	0X0F62
_SPPDATA       	res	1
_SPPCFG        
_SPPCFGbits    	res	1
_SPPEPS        
_SPPEPSbits    	res	1
_SPPCON        
_SPPCONbits    	res	1
_UFRM          
_UFRML         
_UFRMLbits     	res	1
_UFRMH         
_UFRMHbits     	res	1
_UIR           
_UIRbits       	res	1
_UIE           
_UIEbits       	res	1
_UEIR          
_UEIRbits      	res	1
_UEIE          
_UEIEbits      	res	1
_USTAT         
_USTATbits     	res	1
_UCON          
_UCONbits      	res	1
_UADDR         
_UADDRbits     	res	1
_UCFG          
_UCFGbits      	res	1
_UEP0          
_UEP0bits      	res	1
_UEP1          
_UEP1bits      	res	1
_UEP2          
_UEP2bits      	res	1
_UEP3          
_UEP3bits      	res	1
_UEP4          
_UEP4bits      	res	1
_UEP5          
_UEP5bits      	res	1
_UEP6          
_UEP6bits      	res	1
_UEP7          
_UEP7bits      	res	1
_UEP8          
_UEP8bits      	res	1
_UEP9          
_UEP9bits      	res	1
_UEP10         
_UEP10bits     	res	1
_UEP11         
_UEP11bits     	res	1
_UEP12         
_UEP12bits     	res	1
_UEP13         
_UEP13bits     	res	1
_UEP14         
_UEP14bits     	res	1
_UEP15         
_UEP15bits     	res	1
_PORTA         
_PORTAbits     	res	1
_PORTB         
_PORTBbits     	res	1
_PORTC         
_PORTCbits     	res	1
_PORTD         
_PORTDbits     	res	1
_PORTE         
_PORTEbits     	res	1


ustat_pic18f4550_01	udata	0X0F89
_LATA          
_LATAbits      	res	1
_LATB          
_LATBbits      	res	1
_LATC          
_LATCbits      	res	1
_LATD          
_LATDbits      	res	1
_LATE          
_LATEbits      	res	1


ustat_pic18f4550_02	udata	0X0F92
_DDRA          
_DDRAbits      
_TRISA         
_TRISAbits     	res	1
_DDRB          
_DDRBbits      
_TRISB         
_TRISBbits     	res	1
_DDRC          
_DDRCbits      
_TRISC         
_TRISCbits     	res	1
_DDRD          
_DDRDbits      
_TRISD         
_TRISDbits     	res	1
_DDRE          
_DDREbits      
_TRISE         
_TRISEbits     	res	1


ustat_pic18f4550_03	udata	0X0F9B
_OSCTUNE       
_OSCTUNEbits   	res	1


ustat_pic18f4550_04	udata	0X0F9D
_PIE1          
_PIE1bits      	res	1
_PIR1          
_PIR1bits      	res	1
_IPR1          
_IPR1bits      	res	1
_PIE2          
_PIE2bits      	res	1
_PIR2          
_PIR2bits      	res	1
_IPR2          
_IPR2bits      	res	1


ustat_pic18f4550_05	udata	0X0FA6
_EECON1        
_EECON1bits    	res	1
_EECON2        	res	1
_EEDATA        	res	1
_EEADR         	res	1


ustat_pic18f4550_06	udata	0X0FAB
_RCSTA         
_RCSTAbits     	res	1
_TXSTA         
_TXSTAbits     	res	1
_TXREG         	res	1
_RCREG         	res	1
_SPBRG         	res	1
_SPBRGH        	res	1
_T3CON         
_T3CONbits     	res	1
_TMR3          
_TMR3L         	res	1
_TMR3H         	res	1
_CMCON         
_CMCONbits     	res	1
_CVRCON        
_CVRCONbits    	res	1
_CCP1AS        
_CCP1ASbits    
_ECCP1AS       
_ECCP1ASbits   	res	1
_CCP1DEL       
_CCP1DELbits   
_ECCP1DEL      
_ECCP1DELbits  	res	1
_BAUDCON       
_BAUDCONbits   
_BAUDCTL       
_BAUDCTLbits   	res	1


ustat_pic18f4550_07	udata	0X0FBA
_CCP2CON       
_CCP2CONbits   	res	1
_CCPR2         
_CCPR2L        	res	1
_CCPR2H        	res	1
_CCP1CON       
_CCP1CONbits   
_ECCP1CON      
_ECCP1CONbits  	res	1
_CCPR1         
_CCPR1L        	res	1
_CCPR1H        	res	1
_ADCON2        
_ADCON2bits    	res	1
_ADCON1        
_ADCON1bits    	res	1
_ADCON0        
_ADCON0bits    	res	1
_ADRES         
_ADRESL        	res	1
_ADRESH        	res	1
_SSPCON2       
_SSPCON2bits   	res	1
_SSPCON1       
_SSPCON1bits   	res	1
_SSPSTAT       
_SSPSTATbits   	res	1
_SSPADD        	res	1
_SSPBUF        	res	1
_T2CON         
_T2CONbits     	res	1
_PR2           	res	1
_TMR2          	res	1
_T1CON         
_T1CONbits     	res	1
_TMR1          
_TMR1L         	res	1
_TMR1H         	res	1
_RCON          
_RCONbits      	res	1
_WDTCON        
_WDTCONbits    	res	1
_HLVDCON       
_HLVDCONbits   
_LVDCON        
_LVDCONbits    	res	1
_OSCCON        
_OSCCONbits    	res	1


ustat_pic18f4550_08	udata	0X0FD5
_T0CON         
_T0CONbits     	res	1
_TMR0          
_TMR0L         	res	1
_TMR0H         	res	1
_STATUS        
_STATUSbits    	res	1
_FSR2L         	res	1
_FSR2H         	res	1
_PLUSW2        	res	1
_PREINC2       	res	1
_POSTDEC2      	res	1
_POSTINC2      	res	1
_INDF2         	res	1
_BSR           	res	1
_FSR1L         	res	1
_FSR1H         	res	1
_PLUSW1        	res	1
_PREINC1       	res	1
_POSTDEC1      	res	1
_POSTINC1      	res	1
_INDF1         	res	1
_WREG          	res	1
_FSR0L         	res	1
_FSR0H         	res	1
_PLUSW0        	res	1
_PREINC0       	res	1
_POSTDEC0      	res	1
_POSTINC0      	res	1
_INDF0         	res	1
_INTCON3       
_INTCON3bits   	res	1
_INTCON2       
_INTCON2bits   	res	1
_INTCON        
_INTCONbits    	res	1
_PROD          
_PRODL         	res	1
_PRODH         	res	1
_TABLAT        	res	1
_TBLPTR        
_TBLPTRL       	res	1
_TBLPTRH       	res	1
_TBLPTRU       	res	1
_PC            
_PCL           	res	1
_PCLATH        	res	1
_PCLATU        	res	1
_STKPTR        
_STKPTRbits    	res	1
_TOS           
_TOSL          	res	1
_TOSH          	res	1
_TOSU          	res	1

;--------------------------------------------------------
; global & static initialisations
;--------------------------------------------------------
; I code from now on!
; ; Starting pCode block
S_pic18f4550____eeprom_gptrput4	code
___eeprom_gptrput4:
	return
; ; Starting pCode block
S_pic18f4550____eeprom_gptrget4	code
___eeprom_gptrget4:
	movlw	0x00
	return
; ; Starting pCode block
S_pic18f4550____eeprom_gptrput3	code
___eeprom_gptrput3:
	return
; ; Starting pCode block
S_pic18f4550____eeprom_gptrget3	code
___eeprom_gptrget3:
	movlw	0x00
	return
; ; Starting pCode block
S_pic18f4550____eeprom_gptrput2	code
___eeprom_gptrput2:
	return
; ; Starting pCode block
S_pic18f4550____eeprom_gptrget2	code
___eeprom_gptrget2:
	movlw	0x00
	return
; ; Starting pCode block
S_pic18f4550____eeprom_gptrput1	code
___eeprom_gptrput1:
	return
; ; Starting pCode block
S_pic18f4550____eeprom_gptrget1	code
___eeprom_gptrget1:
	movlw	0x00
	return


; Statistics:
; code size:	   24 (0x0018) bytes ( 0.02%)
;           	   12 (0x000c) words
; udata size:	  139 (0x008b) bytes ( 7.76%)
; access size:	    0 (0x0000) bytes


	end
