/* ADSP-BF537 memory map and system MMR addresses: the one copy used by the
 * ISS runner (orgsim-run), the SystemC platform (models/) and the bare-metal
 * firmware runtime (firmware/runtime). Plain C so that bfin-elf-gcc and the
 * host compilers read the same file.
 *
 * Sources (see docs/platform.md): ADSP-BF537 Blackfin Processor Hardware
 * Reference; the register lists of U-Boot's arch/blackfin BF534_def.h and
 * BF536_def.h (EMAC); Linux arch/blackfin mach-bf537 irq.h and dma.h for the
 * peripheral interrupt IDs and the default DMA channel map. Names are the
 * Hardware Reference's.
 */
#ifndef ORGSIM_BF537_H
#define ORGSIM_BF537_H

/* Unsigned constants in C and C++; plain numbers where the header is read
 * by the assembler or, through the C preprocessor with
 * ORGSIM_BF537_PLAIN_NUMBERS, by a linker script (firmware/runtime/
 * runtime.ld.in). Only the memory map below uses it. */
#if defined(__ASSEMBLER__) || defined(ORGSIM_BF537_PLAIN_NUMBERS)
#define BF537_U(x) x
#else
#define BF537_U(x) x##u
#endif

/* ---- memory map ------------------------------------------------------- */
#define BF537_SDRAM_BASE BF537_U(0x00000000)
#define BF537_ASYNC_BASE BF537_U(0x20000000) /* banks 0-3, 1 MB each */
#define BF537_ASYNC_BANK_SIZE BF537_U(0x00100000)
#define BF537_BOOTROM_BASE BF537_U(0xEF000000)
#define BF537_BOOTROM_SIZE BF537_U(0x00000800)
#define BF537_L1_DATA_A BF537_U(0xFF800000) /* 16 KB SRAM + 16 KB SRAM/cache */
#define BF537_L1_DATA_B BF537_U(0xFF900000)
#define BF537_L1_DATA_SIZE BF537_U(0x00008000)
#define BF537_L1_DATA_CACHE_OFFSET BF537_U(0x00004000)
#define BF537_L1_CODE BF537_U(0xFFA00000) /* A 32 KB + B 16 KB SRAM */
#define BF537_L1_CODE_SIZE BF537_U(0x0000C000)
#define BF537_L1_CODE_CACHE BF537_U(0xFFA10000) /* 16 KB SRAM/cache */
#define BF537_L1_CODE_CACHE_SIZE BF537_U(0x00004000)
#define BF537_L1_SCRATCH BF537_U(0xFFB00000)
#define BF537_L1_SCRATCH_SIZE BF537_U(0x00001000)
#define BF537_SYSMMR_BASE BF537_U(0xFFC00000)
#define BF537_SYSMMR_END BF537_U(0xFFE00000)
#define BF537_COREMMR_BASE BF537_U(0xFFE00000)

/* ---- core MMRs (ADSP-BF53x/BF56x Programming Reference) ----------------
 * The ISS serves them (isa/src/core_mmrs.cc, as a register bank); the
 * memory-management block 0xFFE00000-0xFFE01FFF is kept as words indexed by
 * offset / 4 (BF537_MMU_INDEX). */
#define SRAM_BASE_ADDRESS 0xFFE00000u
#define DMEM_CONTROL 0xFFE00004u
#define DCPLB_STATUS 0xFFE00008u
#define DCPLB_FAULT_ADDR 0xFFE0000Cu
#define DCPLB_ADDR0 0xFFE00100u /* n: + 4 * n, 16 entries */
#define DCPLB_DATA0 0xFFE00200u
#define DTEST_COMMAND 0xFFE00300u
#define DTEST_DATA0 0xFFE00400u /* DTEST_DATA1: + 4 */
#define IMEM_CONTROL 0xFFE01004u
#define ICPLB_STATUS 0xFFE01008u
#define ICPLB_FAULT_ADDR 0xFFE0100Cu
#define ICPLB_ADDR0 0xFFE01100u
#define ICPLB_DATA0 0xFFE01200u
#define ITEST_COMMAND 0xFFE01300u
#define ITEST_DATA0 0xFFE01400u
#define BF537_MMU_END 0xFFE02000u
#define BF537_MMU_INDEX(addr) (((addr) - BF537_COREMMR_BASE) / 4u)
#define CPLB_ENTRIES 16
#define EVT0 0xFFE02000u /* EVTn: + 4 * n */
#define EVT_OVERRIDE 0xFFE02100u
#define IMASK 0xFFE02104u
#define IPEND 0xFFE02108u
#define ILAT 0xFFE0210Cu
#define IPRIO 0xFFE02110u
#define TCNTL 0xFFE03000u
#define TPERIOD 0xFFE03004u
#define TSCALE 0xFFE03008u
#define TCOUNT 0xFFE0300Cu
#define DSPID 0xFFE05000u
#define DBGSTAT 0xFFE05008u
#define TBUFCTL 0xFFE06000u
#define TBUFSTAT 0xFFE06004u
#define TBUF 0xFFE06100u
/* IMEM_CONTROL / DMEM_CONTROL */
#define IMEM_ENICPLB 0x0002u
#define IMEM_IMC 0x0004u
#define IMEM_ILOC_SHIFT 3 /* ILOC[3:0]: lock way 0..3 */
#define IMEM_ILOC_MASK 0x0078u
#define IMEM_LRUPRIRST 0x2000u
#define DMEM_ENDCPLB 0x0002u
#define DMEM_DMC_SHIFT 2
#define DMEM_DMC_MASK 0x000Cu
#define DMEM_DMC_AB_SRAM 0x0000u
#define DMEM_DMC_ACACHE_BSRAM 0x0008u
#define DMEM_DMC_AB_CACHE 0x000Cu
#define DMEM_DCBS 0x0010u /* with two cache banks: bank by address bit 23 (else 14) */
/* ICPLB_DATA / DCPLB_DATA */
#define CPLB_VALID 0x00000001u
#define CPLB_LOCK 0x00000002u
#define CPLB_USER_RD 0x00000004u
#define CPLB_USER_WR 0x00000008u
#define CPLB_SUPV_WR 0x00000010u
#define CPLB_DIRTY 0x00000080u
#define CPLB_LRUPRIO 0x00000100u
#define CPLB_L1_CHBL 0x00001000u
#define CPLB_WT 0x00004000u
#define CPLB_L1_AOW 0x00008000u
#define PAGE_SIZE_1KB 0x00000000u
#define PAGE_SIZE_4KB 0x00010000u
#define PAGE_SIZE_1MB 0x00020000u
#define PAGE_SIZE_4MB 0x00030000u
#define PAGE_SIZE_MASK 0x00030000u
#define PAGE_SIZE_SHIFT 16
/* TCNTL */
#define TCNTL_TMPWR 0x0001u
#define TCNTL_TMREN 0x0002u
#define TCNTL_TAUTORLD 0x0004u
#define TCNTL_TINT 0x0008u
/* SEQSTAT fields */
#define SEQSTAT_EXCAUSE_MASK 0x0000003Fu
#define SEQSTAT_HWERRCAUSE_SHIFT 14
#define SEQSTAT_HWERRCAUSE_MASK 0x0007C000u

/* ---- clocks and power (PLL/VR) ---------------------------------------- */
#define PLL_CTL 0xFFC00000u
#define PLL_DIV 0xFFC00004u
#define VR_CTL 0xFFC00008u
#define PLL_STAT 0xFFC0000Cu
#define PLL_LOCKCNT 0xFFC00010u
#define CHIPID 0xFFC00014u
#define PLL_CTL_DF 0x0001u
#define PLL_CTL_PLL_OFF 0x0002u
#define PLL_CTL_STOPCK 0x0008u
#define PLL_CTL_PDWN 0x0020u
#define PLL_CTL_BYPASS 0x0100u
#define PLL_CTL_MSEL_SHIFT 9
#define PLL_CTL_MSEL_MASK 0x7E00u
#define PLL_DIV_SSEL_MASK 0x000Fu
#define PLL_DIV_CSEL_SHIFT 4
#define PLL_DIV_CSEL_MASK 0x0030u
#define PLL_STAT_PLL_LOCKED 0x0020u
#define PLL_LOCKCNT_RESET 0x0200u

/* ---- system interrupt controller -------------------------------------- */
#define SWRST 0xFFC00100u
#define SYSCR 0xFFC00104u
#define SIC_RVECT 0xFFC00108u
#define SIC_IMASK 0xFFC0010Cu
#define SIC_IAR0 0xFFC00110u
#define SIC_IAR1 0xFFC00114u
#define SIC_IAR2 0xFFC00118u
#define SIC_IAR3 0xFFC0011Cu
#define SIC_ISR 0xFFC00120u
#define SIC_IWR 0xFFC00124u

/* Peripheral interrupt IDs (bit numbers in SIC_ISR/IMASK/IWR). */
#define IRQ_PLL_WAKEUP 0
#define IRQ_DMA_ERROR 1
#define IRQ_PERIPHERAL_ERROR 2
#define IRQ_RTC 3
#define IRQ_PPI 4 /* DMA0 */
#define IRQ_SPORT0_RX 5
#define IRQ_SPORT0_TX 6
#define IRQ_SPORT1_RX 7
#define IRQ_SPORT1_TX 8
#define IRQ_TWI 9
#define IRQ_SPI 10
#define IRQ_UART0_RX 11
#define IRQ_UART0_TX 12
#define IRQ_UART1_RX 13
#define IRQ_UART1_TX 14
#define IRQ_CAN_RX 15
#define IRQ_CAN_TX 16
#define IRQ_MAC_RX 17 /* DMA1, shared with port H interrupt A */
#define IRQ_MAC_TX 18 /* DMA2, shared with port H interrupt B */
#define IRQ_TIMER0 19 /* timers 0-7: 19-26 */
#define IRQ_PORTFG_A 27
#define IRQ_PORTG_B 28
#define IRQ_MDMA0 29
#define IRQ_MDMA1 30
#define IRQ_WATCHDOG 31 /* shared with port F interrupt B */

/* ---- watchdog, RTC ---------------------------------------------------- */
#define WDOG_CTL 0xFFC00200u
#define WDOG_CNT 0xFFC00204u
#define WDOG_STAT 0xFFC00208u
#define RTC_STAT 0xFFC00300u
#define RTC_ICTL 0xFFC00304u
#define RTC_ISTAT 0xFFC00308u
#define RTC_SWCNT 0xFFC0030Cu
#define RTC_ALARM 0xFFC00310u
#define RTC_PREN 0xFFC00314u
#define WDOG_WDEV_RESET 0x0000u
#define WDOG_WDEV_NMI 0x0002u
#define WDOG_WDEV_GPI 0x0004u
#define WDOG_WDEV_NONE 0x0006u
#define WDOG_WDEV_MASK 0x0006u
#define WDOG_WDEN_MASK 0x0FF0u
#define WDOG_DISABLE 0x0AD0u /* WDEN = 0xAD */
#define WDOG_WDRO 0x8000u
/* RTC_STAT fields; RTC_ICTL/RTC_ISTAT event bits */
#define RTC_SECONDS_MASK 0x0000003Fu
#define RTC_MINUTES_SHIFT 6
#define RTC_HOURS_SHIFT 12
#define RTC_DAYS_SHIFT 17
#define RTC_STOPWATCH 0x0001u
#define RTC_ALARM_EVENT 0x0002u
#define RTC_SECOND_EVENT 0x0004u
#define RTC_MINUTE_EVENT 0x0008u
#define RTC_HOUR_EVENT 0x0010u
#define RTC_DAY_EVENT 0x0020u
#define RTC_DAY_ALARM 0x0040u
#define RTC_WRITE_PENDING 0x4000u /* ISTAT */
#define RTC_WRITE_COMPLETE 0x8000u
#define RTC_PREN_EN 0x0001u

/* ---- UARTs ------------------------------------------------------------ */
#define UART0_BASE 0xFFC00400u
#define UART1_BASE 0xFFC02000u
#define UART_THR 0x00u /* also RBR, DLL */
#define UART_RBR 0x00u
#define UART_DLL 0x00u
#define UART_IER 0x04u /* also DLH */
#define UART_DLH 0x04u
#define UART_IIR 0x08u
#define UART_LCR 0x0Cu
#define UART_MCR 0x10u
#define UART_LSR 0x14u
#define UART_MSR 0x18u
#define UART_SCR 0x1Cu
#define UART_GCTL 0x24u
#define UART_LCR_DLAB 0x80u
#define UART_LSR_DR 0x01u
#define UART_LSR_OE 0x02u
#define UART_LSR_PE 0x04u
#define UART_LSR_FE 0x08u
#define UART_LSR_BI 0x10u
#define UART_LSR_THRE 0x20u
#define UART_LSR_TEMT 0x40u
#define UART_IER_ERBFI 0x01u
#define UART_IER_ETBEI 0x02u
#define UART_IER_ELSI 0x04u
#define UART_GCTL_UCEN 0x01u
#define UART_LCR_WLS_8 0x03u
#define UART_LCR_STB 0x04u
#define UART_LCR_PEN 0x08u
#define UART_IIR_NINT 0x01u
#define UART_IIR_THRE 0x02u /* IIR STATUS b2:1 = 01: THR empty */
#define UART_IIR_RDR 0x04u  /* 10: receive data ready */
#define UART_IIR_RLS 0x06u  /* 11: receive line status */
#define UART_LCR_WLS_MASK 0x03u /* word length 5 + WLS */
#define UART_LCR_EPS 0x10u
#define UART_LCR_STP 0x20u
#define UART_LCR_SB 0x40u
#define UART_MCR_LOOP_ENA 0x10u

/* ---- SPORTs (not modelled; orgsim-run reads their registers as 0) ------ */
#define SPORT0_BASE 0xFFC00800u
#define SPORT1_BASE 0xFFC00900u
#define SPORT_MMR_SIZE 0x60u

/* ---- SPI -------------------------------------------------------------- */
#define SPI_CTL 0xFFC00500u
#define SPI_FLG 0xFFC00504u
#define SPI_STAT 0xFFC00508u
#define SPI_TDBR 0xFFC0050Cu
#define SPI_RDBR 0xFFC00510u
#define SPI_BAUD 0xFFC00514u
#define SPI_SHADOW 0xFFC00518u
#define SPI_TIMOD_RX 0x0000u /* start on RDBR read */
#define SPI_TIMOD_TX 0x0001u /* start on TDBR write */
#define SPI_TIMOD_DMA_RX 0x0002u
#define SPI_TIMOD_DMA_TX 0x0003u
#define SPI_SZ 0x0004u
#define SPI_GM 0x0008u
#define SPI_PSSE 0x0010u
#define SPI_EMISO 0x0020u
#define SPI_SIZE16 0x0100u
#define SPI_LSBF 0x0200u
#define SPI_CPHA 0x0400u
#define SPI_CPOL 0x0800u
#define SPI_MSTR 0x1000u
#define SPI_WOM 0x2000u
#define SPI_SPE 0x4000u
#define SPI_STAT_SPIF 0x0001u
#define SPI_STAT_MODF 0x0002u
#define SPI_STAT_TXE 0x0004u
#define SPI_STAT_TXS 0x0008u
#define SPI_STAT_RBSY 0x0010u
#define SPI_STAT_RXS 0x0020u
#define SPI_STAT_TXCOL 0x0040u
/* SPI_FLG: FLSn enables slave select n, FLGn is its level */
#define SPI_FLG_FLS(n) (1u << (n))
#define SPI_FLG_FLG(n) (1u << ((n) + 8))

/* ---- general-purpose timers ------------------------------------------- */
#define TIMER0_CONFIG 0xFFC00600u /* timer n: + n * 0x10 */
#define TIMER_STRIDE 0x10u
#define TIMER_CONFIG 0x0u
#define TIMER_COUNTER 0x4u
#define TIMER_PERIOD 0x8u
#define TIMER_WIDTH 0xCu
#define TIMER_ENABLE 0xFFC00680u
#define TIMER_DISABLE 0xFFC00684u
#define TIMER_STATUS 0xFFC00688u
#define TMODE_PWM_OUT 0x0001u
#define TMODE_WDTH_CAP 0x0002u
#define TMODE_EXT_CLK 0x0003u
#define TIMER_PULSE_HI 0x0004u
#define TIMER_PERIOD_CNT 0x0008u
#define TIMER_IRQ_ENA 0x0010u
#define TIMER_TIN_SEL 0x0020u
#define TIMER_OUT_DIS 0x0040u
#define TIMER_CLK_SEL 0x0080u
#define TIMER_TOGGLE_HI 0x0100u
#define TIMER_EMU_RUN 0x0200u
#define TIMER_ERR_TYP_MASK 0xC000u
#define TIMER_ERR_TYP_SHIFT 14 /* 01 overflow, 10 period error, 11 width error */
#define TIMER_TMODE_MASK 0x0003u
/* TIMER_STATUS bits of timer n (0-7) */
#define TIMER_STATUS_TIMIL(n) (1u << ((n) < 4 ? (n) : (n) + 12))
#define TIMER_STATUS_TOVF(n) (1u << ((n) < 4 ? (n) + 4 : (n) + 16))
#define TIMER_STATUS_TRUN(n) (1u << ((n) < 4 ? (n) + 12 : (n) + 24))

/* ---- GPIO ports F, G, H ----------------------------------------------- */
#define PORTFIO_BASE 0xFFC00700u
#define PORTGIO_BASE 0xFFC01500u
#define PORTHIO_BASE 0xFFC01700u
#define PORTIO_DATA 0x00u
#define PORTIO_CLEAR 0x04u
#define PORTIO_SET 0x08u
#define PORTIO_TOGGLE 0x0Cu
#define PORTIO_MASKA 0x10u
#define PORTIO_MASKA_CLEAR 0x14u
#define PORTIO_MASKA_SET 0x18u
#define PORTIO_MASKA_TOGGLE 0x1Cu
#define PORTIO_MASKB 0x20u
#define PORTIO_MASKB_CLEAR 0x24u
#define PORTIO_MASKB_SET 0x28u
#define PORTIO_MASKB_TOGGLE 0x2Cu
#define PORTIO_DIR 0x30u
#define PORTIO_POLAR 0x34u
#define PORTIO_EDGE 0x38u
#define PORTIO_BOTH 0x3Cu
#define PORTIO_INEN 0x40u
#define PORTF_FER 0xFFC03200u
#define PORTG_FER 0xFFC03204u
#define PORTH_FER 0xFFC03208u
#define PORT_MUX 0xFFC0320Cu

/* ---- EBIU ------------------------------------------------------------- */
#define EBIU_AMGCTL 0xFFC00A00u
#define EBIU_AMBCTL0 0xFFC00A04u
#define EBIU_AMBCTL1 0xFFC00A08u
#define EBIU_SDGCTL 0xFFC00A10u
#define EBIU_SDBCTL 0xFFC00A14u
#define EBIU_SDRRC 0xFFC00A18u
#define EBIU_SDSTAT 0xFFC00A1Cu
#define EBIU_SDSTAT_SDCI 0x0001u
#define EBIU_SDSTAT_SDSRA 0x0002u
#define EBIU_SDSTAT_SDPUA 0x0004u
#define EBIU_SDSTAT_SDRS 0x0008u
#define EBIU_SDSTAT_SDEASE 0x0010u
#define EBIU_SDSTAT_BGSTAT 0x0020u
#define EBIU_SDGCTL_SCTLE 0x00000001u
#define EBIU_SDGCTL_CL_SHIFT 2
#define EBIU_SDGCTL_TRAS_SHIFT 6
#define EBIU_SDGCTL_TRP_SHIFT 11
#define EBIU_SDGCTL_TRCD_SHIFT 15
#define EBIU_SDGCTL_TWR_SHIFT 19
#define EBIU_SDGCTL_PUPSD 0x00200000u
#define EBIU_SDGCTL_PSM 0x00400000u
#define EBIU_SDGCTL_PSS 0x00800000u
#define EBIU_SDGCTL_SRFS 0x01000000u
#define EBIU_SDGCTL_EBUFE 0x02000000u
#define EBIU_SDGCTL_FBBRW 0x04000000u
#define EBIU_SDGCTL_EMREN 0x10000000u
#define EBIU_SDGCTL_TCSR 0x20000000u
#define EBIU_SDGCTL_CDDBG 0x40000000u
#define EBIU_SDBCTL_EBE 0x0001u
#define EBIU_SDBCTL_EBSZ_SHIFT 1 /* 0: 16 MB ... 5: 512 MB */
#define EBIU_SDBCTL_EBCAW_SHIFT 4 /* 0: 8 ... 3: 11 column bits */

/* ---- DMA -------------------------------------------------------------- */
#define DMA_TC_PER 0xFFC00B0Cu
#define DMA_TC_CNT 0xFFC00B10u
#define DMA0_BASE 0xFFC00C00u /* peripheral channel n: + n * 0x40 */
#define DMA_CHANNEL_STRIDE 0x40u
#define MDMA_D0_BASE 0xFFC00F00u
#define MDMA_S0_BASE 0xFFC00F40u
#define MDMA_D1_BASE 0xFFC00F80u
#define MDMA_S1_BASE 0xFFC00FC0u
#define DMA_NEXT_DESC_PTR 0x00u
#define DMA_START_ADDR 0x04u
#define DMA_CONFIG 0x08u
#define DMA_X_COUNT 0x10u
#define DMA_X_MODIFY 0x14u
#define DMA_Y_COUNT 0x18u
#define DMA_Y_MODIFY 0x1Cu
#define DMA_CURR_DESC_PTR 0x20u
#define DMA_CURR_ADDR 0x24u
#define DMA_IRQ_STATUS 0x28u
#define DMA_PERIPHERAL_MAP 0x2Cu
#define DMA_CURR_X_COUNT 0x30u
#define DMA_CURR_Y_COUNT 0x38u
#define DMAEN 0x0001u
#define WNR 0x0002u
#define WDSIZE_8 0x0000u
#define WDSIZE_16 0x0004u
#define WDSIZE_32 0x0008u
#define DMA2D 0x0010u
#define RESTART 0x0020u
#define DI_SEL 0x0040u
#define DI_EN 0x0080u
#define NDSIZE_SHIFT 8
#define FLOW_SHIFT 12
#define FLOW_STOP 0x0000u
#define FLOW_AUTO 0x1000u
#define FLOW_ARRAY 0x4000u
#define FLOW_SMALL 0x6000u
#define FLOW_LARGE 0x7000u
#define DMA_DONE 0x0001u
#define DMA_ERR 0x0002u
#define DFETCH 0x0004u
#define DMA_RUN 0x0008u
#define PMAP_SHIFT 12
#define CTYPE 0x0040u
/* Default peripheral map (DMAx_PERIPHERAL_MAP.PMAP). */
#define DMA_PMAP_PPI 0
#define DMA_PMAP_EMAC_RX 1
#define DMA_PMAP_EMAC_TX 2
#define DMA_PMAP_SPORT0_RX 3
#define DMA_PMAP_SPORT0_TX 4
#define DMA_PMAP_SPORT1_RX 5
#define DMA_PMAP_SPORT1_TX 6
#define DMA_PMAP_SPI 7
#define DMA_PMAP_UART0_RX 8
#define DMA_PMAP_UART0_TX 9
#define DMA_PMAP_UART1_RX 10
#define DMA_PMAP_UART1_TX 11

/* ---- PPI -------------------------------------------------------------- */
#define PPI_CONTROL 0xFFC01000u
#define PPI_STATUS 0xFFC01004u
#define PPI_COUNT 0xFFC01008u
#define PPI_DELAY 0xFFC0100Cu
#define PPI_FRAME 0xFFC01010u
#define PPI_PORT_EN 0x0001u
#define PPI_PORT_DIR 0x0002u
#define PPI_XFR_TYPE_SHIFT 2
#define PPI_PORT_CFG_SHIFT 4
#define PPI_FLD_SEL 0x0040u
#define PPI_PACK_EN 0x0080u
#define PPI_SKIP_EN 0x0200u
#define PPI_SKIP_EO 0x0400u
#define PPI_DLEN_SHIFT 11
#define PPI_POLC 0x4000u
#define PPI_POLS 0x8000u
#define PPI_XFR_TYPE_MASK 0x000Cu
#define PPI_PORT_CFG_MASK 0x0030u
#define PPI_DLEN_MASK 0x3800u
/* PPI_STATUS (write 1 to clear on BF537) */
#define PPI_LT_ERR_OVR 0x0100u
#define PPI_LT_ERR_UNDR 0x0200u
#define PPI_FLD 0x0400u
#define PPI_FT_ERR 0x0800u
#define PPI_OVR 0x1000u
#define PPI_UNDR 0x2000u
#define PPI_ERR_DET 0x4000u
#define PPI_ERR_NCOR 0x8000u

/* ---- TWI -------------------------------------------------------------- */
#define TWI_CLKDIV 0xFFC01400u
#define TWI_CONTROL 0xFFC01404u
#define TWI_SLAVE_CTL 0xFFC01408u
#define TWI_SLAVE_STAT 0xFFC0140Cu
#define TWI_SLAVE_ADDR 0xFFC01410u
#define TWI_MASTER_CTL 0xFFC01414u
#define TWI_MASTER_STAT 0xFFC01418u
#define TWI_MASTER_ADDR 0xFFC0141Cu
#define TWI_INT_STAT 0xFFC01420u
#define TWI_INT_MASK 0xFFC01424u
#define TWI_FIFO_CTL 0xFFC01428u
#define TWI_FIFO_STAT 0xFFC0142Cu
#define TWI_XMT_DATA8 0xFFC01480u
#define TWI_XMT_DATA16 0xFFC01484u
#define TWI_RCV_DATA8 0xFFC01488u
#define TWI_RCV_DATA16 0xFFC0148Cu
#define TWI_CONTROL_PRESCALE_MASK 0x007Fu
#define TWI_ENA 0x0080u
#define TWI_SCCB 0x0200u
#define TWI_CLKLOW(n) ((n) & 0xFFu)
#define TWI_CLKHI(n) (((n) & 0xFFu) << 8)
#define TWI_MEN 0x0001u /* TWI_MASTER_CTL */
#define TWI_MADD_LEN 0x0002u
#define TWI_MDIR 0x0004u /* 1: master receive */
#define TWI_FAST 0x0008u
#define TWI_STOP 0x0010u
#define TWI_RSTART 0x0020u
#define TWI_DCNT_SHIFT 6
#define TWI_DCNT_MASK 0x3FC0u
#define TWI_MPROG 0x0001u /* TWI_MASTER_STAT */
#define TWI_LOSTARB 0x0002u
#define TWI_ANAK 0x0004u
#define TWI_DNAK 0x0008u
#define TWI_BUFRDERR 0x0010u
#define TWI_BUFWRERR 0x0020u
#define TWI_BUSBUSY 0x0100u
#define TWI_INT_SINIT 0x0001u /* TWI_INT_STAT / TWI_INT_MASK */
#define TWI_INT_SCOMP 0x0002u
#define TWI_INT_SERR 0x0004u
#define TWI_INT_SOVF 0x0008u
#define TWI_INT_MCOMP 0x0010u
#define TWI_INT_MERR 0x0020u
#define TWI_INT_XMTSERV 0x0040u
#define TWI_INT_RCVSERV 0x0080u
#define TWI_XMTFLUSH 0x0001u /* TWI_FIFO_CTL */
#define TWI_RCVFLUSH 0x0002u
#define TWI_XMTSTAT_MASK 0x0003u /* TWI_FIFO_STAT: 0 empty, 1 one byte, 3 full */
#define TWI_RCVSTAT_MASK 0x000Cu
#define TWI_RCVSTAT_SHIFT 2
#define TWI_BASE 0xFFC01400u
#define TWI_SDAOVR 0x4000u /* TWI_MASTER_CTL */
#define TWI_SCLOVR 0x8000u
#define TWI_SDASEN 0x0040u /* TWI_MASTER_STAT */
#define TWI_SCLSEN 0x0080u
#define TWI_XMTINTLEN 0x0004u /* TWI_FIFO_CTL */
#define TWI_RCVINTLEN 0x0008u

/* ---- EMAC ------------------------------------------------------------- */
#define EMAC_BASE 0xFFC03000u
#define EMAC_OPMODE 0xFFC03000u
#define EMAC_ADDRLO 0xFFC03004u
#define EMAC_ADDRHI 0xFFC03008u
#define EMAC_HASHLO 0xFFC0300Cu
#define EMAC_HASHHI 0xFFC03010u
#define EMAC_STAADD 0xFFC03014u
#define EMAC_STADAT 0xFFC03018u
#define EMAC_FLC 0xFFC0301Cu
#define EMAC_SYSCTL 0xFFC03060u
#define EMAC_SYSTAT 0xFFC03064u
#define EMAC_RX_STAT 0xFFC03068u
#define EMAC_RX_STKY 0xFFC0306Cu
#define EMAC_RX_IRQE 0xFFC03070u
#define EMAC_TX_STAT 0xFFC03074u
#define EMAC_TX_STKY 0xFFC03078u
#define EMAC_TX_IRQE 0xFFC0307Cu
#define EMAC_MMC_CTL 0xFFC03080u
#define EMAC_OPMODE_RE 0x00000001u
#define EMAC_OPMODE_ASTP 0x00000002u
#define EMAC_OPMODE_PR 0x00000080u
#define EMAC_OPMODE_PSF 0x00000800u
#define EMAC_OPMODE_RAF 0x00001000u
#define EMAC_OPMODE_TE 0x00010000u
#define EMAC_OPMODE_DTXPAD 0x00020000u
#define EMAC_OPMODE_DTXCRC 0x00040000u
#define EMAC_OPMODE_RMII 0x01000000u
#define EMAC_OPMODE_FDMODE 0x04000000u
#define EMAC_OPMODE_LB 0x08000000u
#define EMAC_STAADD_STABUSY 0x0001u
#define EMAC_STAADD_STAOP 0x0002u /* 1: write */
#define EMAC_STAADD_REGAD_SHIFT 6
#define EMAC_STAADD_PHYAD_SHIFT 11
#define EMAC_SYSCTL_PHYIE 0x0001u
#define EMAC_SYSCTL_RXDWA 0x0002u
#define EMAC_SYSCTL_RXCKS 0x0004u
#define EMAC_SYSCTL_MDCDIV_SHIFT 8
#define EMAC_RX_FRLEN_MASK 0x000007FFu
#define EMAC_RX_COMP 0x00001000u
#define EMAC_RX_OK 0x00002000u
#define EMAC_RX_ACCEPT 0x80000000u
#define EMAC_TX_COMP 0x00000001u
#define EMAC_TX_OK 0x00000002u
/* The rest of the EMAC map and bits (U-Boot BF536_def.h, bits/emac.h). */
#define EMAC_VLAN1 0xFFC03020u
#define EMAC_VLAN2 0xFFC03024u
#define EMAC_WKUP_CTL 0xFFC0302Cu
#define EMAC_WKUP_FFMSK0 0xFFC03030u /* .. FFMSK3 0x3C */
#define EMAC_WKUP_FFCMD 0xFFC03040u
#define EMAC_WKUP_FFOFF 0xFFC03044u
#define EMAC_WKUP_FFCRC0 0xFFC03048u
#define EMAC_WKUP_FFCRC1 0xFFC0304Cu
#define EMAC_MMC_RIRQS 0xFFC03084u
#define EMAC_MMC_RIRQE 0xFFC03088u
#define EMAC_MMC_TIRQS 0xFFC0308Cu
#define EMAC_MMC_TIRQE 0xFFC03090u
#define EMAC_RXC_OK 0xFFC03100u /* RX counters: 24 words to 0x15C */
#define EMAC_RXC_FCS 0xFFC03104u
#define EMAC_RXC_ALIGN 0xFFC03108u
#define EMAC_RXC_OCTET 0xFFC0310Cu
#define EMAC_RXC_DMAOVF 0xFFC03110u
#define EMAC_RXC_UNICST 0xFFC03114u
#define EMAC_RXC_MULTI 0xFFC03118u
#define EMAC_RXC_BROAD 0xFFC0311Cu
#define EMAC_RXC_LONG 0xFFC03128u
#define EMAC_RXC_MACCTL 0xFFC0312Cu
#define EMAC_RXC_ALLFRM 0xFFC03138u
#define EMAC_RXC_ALLOCT 0xFFC0313Cu
#define EMAC_RXC_TYPED 0xFFC03140u
#define EMAC_RXC_SHORT 0xFFC03144u
#define EMAC_RXC_EQ64 0xFFC03148u
#define EMAC_RXC_LT128 0xFFC0314Cu
#define EMAC_RXC_GE1024 0xFFC0315Cu
#define EMAC_TXC_OK 0xFFC03180u /* TX counters: 23 words to 0x1D8 */
#define EMAC_TXC_OCTET 0xFFC0318Cu
#define EMAC_TXC_UNICST 0xFFC031A4u
#define EMAC_TXC_MULTI 0xFFC031A8u
#define EMAC_TXC_BROAD 0xFFC031ACu
#define EMAC_TXC_ALLFRM 0xFFC031B8u
#define EMAC_TXC_ALLOCT 0xFFC031BCu
#define EMAC_TXC_EQ64 0xFFC031C0u
#define EMAC_TXC_ABORT 0xFFC031D8u
#define EMAC_OPMODE_HU 0x00000010u
#define EMAC_OPMODE_HM 0x00000020u
#define EMAC_OPMODE_PAM 0x00000040u
#define EMAC_OPMODE_IFE 0x00000100u
#define EMAC_OPMODE_DBF 0x00000200u
#define EMAC_OPMODE_PBF 0x00000400u
#define EMAC_OPMODE_DC 0x00080000u
#define EMAC_OPMODE_RMII_10 0x02000000u
#define EMAC_OPMODE_DRO 0x10000000u
#define EMAC_STAADD_STADISPRE 0x0004u
#define EMAC_STAADD_STAIE 0x0008u
#define EMAC_STAADD_REGAD_MASK 0x07C0u
#define EMAC_STAADD_PHYAD_MASK 0xF800u
#define EMAC_FLC_FLCBUSY 0x0001u
#define EMAC_FLC_PCF 0x0004u
#define EMAC_SYSCTL_MDCDIV_MASK 0x3F00u
#define EMAC_SYSTAT_PHYINT 0x0001u
#define EMAC_SYSTAT_MMCINT 0x0002u
#define EMAC_SYSTAT_RXFSINT 0x0004u
#define EMAC_SYSTAT_TXFSINT 0x0008u
#define EMAC_SYSTAT_WAKEDET 0x0010u
#define EMAC_SYSTAT_RXDMAERR 0x0020u
#define EMAC_SYSTAT_TXDMAERR 0x0040u
#define EMAC_SYSTAT_STMDONE 0x0080u
#define EMAC_RX_LONG 0x00004000u
#define EMAC_RX_ALIGN 0x00008000u
#define EMAC_RX_CRC 0x00010000u
#define EMAC_RX_LEN 0x00020000u
#define EMAC_RX_FRAG 0x00040000u
#define EMAC_RX_ADDR 0x00080000u
#define EMAC_RX_DMAO 0x00100000u
#define EMAC_RX_PHY 0x00200000u
#define EMAC_RX_LATE 0x00400000u
#define EMAC_RX_RANGE 0x00800000u
#define EMAC_RX_MULTI 0x01000000u
#define EMAC_RX_BROAD 0x02000000u
#define EMAC_RX_CTL 0x04000000u
#define EMAC_RX_UCTL 0x08000000u
#define EMAC_RX_TYPE 0x10000000u
#define EMAC_RX_VLAN1 0x20000000u
#define EMAC_RX_VLAN2 0x40000000u
#define EMAC_TX_ECOLL 0x00000004u
#define EMAC_TX_LATE 0x00000008u
#define EMAC_TX_DMAU 0x00000010u
#define EMAC_TX_EDEFER 0x00000020u
#define EMAC_TX_BROAD 0x00000040u
#define EMAC_TX_MULTI 0x00000080u
#define EMAC_TX_CRS 0x00002000u
#define EMAC_TX_LOSS 0x00004000u
#define EMAC_TX_FRLEN_SHIFT 16
#define EMAC_TX_FRLEN_MASK 0x07FF0000u
#define EMAC_MMC_RSTC 0x0001u
#define EMAC_MMC_CROLL 0x0002u
#define EMAC_MMC_CCOR 0x0004u
#define EMAC_MMC_MMCE 0x0008u

/* ---- orgsim's simulation-control block --------------------------------
 * Not a BF537 peripheral: a small MMR block in a reserved part of the system
 * MMR space through which firmware emits trace markers ("frame start", "SURF
 * done") and may end a run, at the cost of one MMR store
 * (docs/platform.md, "Simulation control"). */
#define ORGSIM_CTL_BASE 0xFFC07F00u
#define ORGSIM_CTL_MARKER 0xFFC07F00u /* write: address of a NUL-terminated name */
#define ORGSIM_CTL_VALUE 0xFFC07F04u  /* write: value attached to the next marker */
#define ORGSIM_CTL_EXIT 0xFFC07F08u   /* write: ends the run with this exit code */

#endif /* ORGSIM_BF537_H */
