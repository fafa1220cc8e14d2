/* MPS2 FPGA images AN386 (Cortex-M4F) and AN500 (Cortex-M7) as QEMU models them:
   4 MB ZBT SSRAM at 0x0 for code, 4 MB at 0x20000000 for data. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
