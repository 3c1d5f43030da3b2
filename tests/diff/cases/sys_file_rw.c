/* stdio file I/O through the syscall layer: fopen/fwrite/fclose/fopen/fread/fseek/ftell,
   append mode, remove; all in the current directory. */
/* Note: libgloss-bfin's _unlink passes the path itself in R0 where the simulators
   expect the address of an argument block, so remove()/unlink() fail (both sims). */
#include <stdio.h>
#include <string.h>

int main(void) {
  const char *name = "diff_file_rw.tmp";
  FILE *f = fopen(name, "wb");
  if (!f) { printf("fopen w failed\n"); return 1; }
  unsigned char buf[1000];
  for (int i = 0; i < 1000; i++) buf[i] = (unsigned char)(i * 13 + 7);
  size_t w = fwrite(buf, 1, sizeof buf, f);
  printf("wrote %u\n", (unsigned)w);
  printf("fclose=%d\n", fclose(f));
  f = fopen(name, "rb");
  if (!f) { printf("fopen r failed\n"); return 1; }
  unsigned char rd[1000];
  memset(rd, 0, sizeof rd);
  size_t r = fread(rd, 1, 400, f);
  long at = ftell(f);
  printf("read %u ftell %ld match %d\n", (unsigned)r, at, memcmp(rd, buf, 400) == 0);
  fseek(f, 900, SEEK_SET);
  r = fread(rd, 1, 400, f);
  printf("read at 900: %u eof=%d first=%u\n", (unsigned)r, feof(f) != 0, rd[0]);
  fseek(f, -10, SEEK_END);
  long pos = ftell(f);
  int byte = fgetc(f);
  printf("ftell after SEEK_END-10: %ld byte=%d\n", pos, byte);
  fseek(f, 5, SEEK_SET);
  fseek(f, 10, SEEK_CUR);
  pos = ftell(f);
  byte = fgetc(f);
  printf("SEEK_CUR: %ld byte=%d\n", pos, byte);
  rewind(f);
  printf("rewind byte=%d\n", fgetc(f));
  fclose(f);
  f = fopen(name, "ab");
  fputs("tail", f);
  fclose(f);
  f = fopen(name, "rb");
  fseek(f, 0, SEEK_END);
  printf("size after append %ld\n", ftell(f));
  fseek(f, -4, SEEK_END);
  char t[5] = {0};
  fread(t, 1, 4, f);
  printf("tail=[%s]\n", t);
  fclose(f);
  printf("remove=%d\n", remove(name));
  printf("reopen after remove: %s\n", fopen(name, "rb") ? "exists" : "gone");
  return 0;
}
