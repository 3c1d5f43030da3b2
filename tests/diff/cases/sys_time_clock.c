/* time(), clock(), gettimeofday(): print only properties that are the same on every run. */
#include <stdio.h>
#include <sys/time.h>
#include <time.h>

int main(void) {
  time_t t0 = time(NULL), t1;
  time(&t1);
  printf("time non-zero: %d\n", t0 != 0);
  printf("time after 2020: %d\n", t0 > 1577836800);
  printf("time monotonic: %d\n", t1 >= t0);
  clock_t c0 = clock();
  volatile unsigned x = 0;
  for (int i = 0; i < 20000; i++) x += i;
  clock_t c1 = clock();
  printf("clock non-negative: %d\n", c0 >= 0 && c1 >= 0);
  printf("clock monotonic: %d\n", c1 >= c0);
  printf("CLOCKS_PER_SEC positive: %d\n", CLOCKS_PER_SEC > 0);
  struct timeval tv;
  int r = gettimeofday(&tv, NULL);
  printf("gettimeofday ok: %d usec in range: %d close to time(): %d\n", r == 0,
         tv.tv_usec >= 0 && tv.tv_usec < 1000000, tv.tv_sec - t0 >= 0 && tv.tv_sec - t0 < 100);
  time_t fixed = 1000000000;
  struct tm *tm = gmtime(&fixed);
  char buf[64];
  strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S %a %j", tm);
  printf("gmtime(1e9) = %s\n", buf);
  fixed = 0x7fffffff;
  tm = gmtime(&fixed);
  printf("gmtime(2^31-1) = %04d-%02d-%02d %02d:%02d:%02d wday %d\n", tm->tm_year + 1900,
         tm->tm_mon + 1, tm->tm_mday, tm->tm_hour, tm->tm_min, tm->tm_sec, tm->tm_wday);
  struct tm in = {0};
  in.tm_year = 124; in.tm_mon = 1; in.tm_mday = 29; in.tm_hour = 12;
  printf("mktime-ish day of year: %d\n", (mktime(&in), in.tm_yday));
  return 0;
}
