/* The organism's command-line keys (organism.h, docs/firmware.md). Pure C:
 * built for the host tests too. */
#include <orgsim/organism.h>
#include <stdio.h>
#include <string.h>

static const char *value_of(const char *word, const char *key) {
  const size_t n = strlen(key);
  return strncmp(word, key, n) == 0 && word[n] == '=' ? word + n + 1 : 0;
}

const char *org_arg(int argc, char **argv, const char *key) {
  const char *found = 0;
  for (int k = 1; k < argc; ++k) {
    const char *v = value_of(argv[k], key);
    if (v) found = v; /* the last one counts, as with --set */
  }
  return found;
}

static int parse_uint(const char *s, uint32_t *out) {
  uint32_t v = 0;
  unsigned base = 10;
  if (s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    s += 2;
  }
  if (!*s) return -1;
  for (; *s; ++s) {
    unsigned d;
    if (*s >= '0' && *s <= '9')
      d = (unsigned)(*s - '0');
    else if (base == 16 && *s >= 'a' && *s <= 'f')
      d = (unsigned)(*s - 'a' + 10);
    else if (base == 16 && *s >= 'A' && *s <= 'F')
      d = (unsigned)(*s - 'A' + 10);
    else
      return -1;
    if (v > (0xFFFFFFFFu - d) / base) return -1;
    v = v * base + d;
  }
  *out = v;
  return 0;
}

uint32_t org_arg_uint(int argc, char **argv, const char *key, uint32_t fallback, int *bad) {
  const char *v = org_arg(argc, argv, key);
  uint32_t n;
  if (!v) return fallback;
  if (parse_uint(v, &n)) {
    if (bad) *bad = -1;
    return fallback;
  }
  return n;
}

static int parse_mac(const char *s, uint8_t mac[6]) {
  for (int k = 0; k < 6; ++k) {
    unsigned byte = 0;
    for (int d = 0; d < 2; ++d, ++s) {
      const char c = *s;
      unsigned x;
      if (c >= '0' && c <= '9')
        x = (unsigned)(c - '0');
      else if (c >= 'a' && c <= 'f')
        x = (unsigned)(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        x = (unsigned)(c - 'A' + 10);
      else
        return -1;
      byte = byte << 4 | x;
    }
    mac[k] = (uint8_t)byte;
    if (k < 5 && *s++ != ':') return -1;
  }
  if (*s) return -1;
  /* A station address: not multicast/broadcast (bit 0 of the first byte). */
  return mac[0] & 1 ? -1 : 0;
}

int org_parse_args(int argc, char **argv, struct org_config *cfg, char *err, unsigned err_size) {
  memset(cfg, 0, sizeof *cfg);
  strcpy(cfg->role, "idle");
  int have_mac = 0;
  for (int k = 1; k < argc; ++k) {
    const char *w = argv[k];
    const char *v;
    uint32_t n;
    if (!strchr(w, '=')) {
      snprintf(err, err_size, "argument '%s' is not KEY=VALUE", w);
      return -1;
    }
    if ((v = value_of(w, "id"))) {
      if (parse_uint(v, &n) || n < 1 || n > 255) {
        snprintf(err, err_size, "id=%s: expected a module id 1-255", v);
        return -1;
      }
      cfg->id = (uint8_t)n;
    } else if ((v = value_of(w, "role"))) {
      if (!*v || strlen(v) > ORG_ROLE_MAX) {
        snprintf(err, err_size, "role=%s: expected a name of 1-%u characters", v, ORG_ROLE_MAX);
        return -1;
      }
      strcpy(cfg->role, v);
    } else if ((v = value_of(w, "mac"))) {
      if (parse_mac(v, cfg->mac)) {
        snprintf(err, err_size, "mac=%s: expected a unicast MAC like 3a:15:02:56:44:41", v);
        return -1;
      }
      have_mac = 1;
    } else if ((v = value_of(w, "master"))) {
      if (parse_uint(v, &n) || n > 1) {
        snprintf(err, err_size, "master=%s: expected 0 or 1", v);
        return -1;
      }
      cfg->master = (uint8_t)n;
    } else if ((v = value_of(w, "rto"))) {
      if (parse_uint(v, &n) || n < 1 || n > 10000) {
        snprintf(err, err_size, "rto=%s: expected milliseconds 1-10000", v);
        return -1;
      }
      cfg->rto_ms = n;
    } else if ((v = value_of(w, "quiet"))) {
      if (parse_uint(v, &n) || n > 1) {
        snprintf(err, err_size, "quiet=%s: expected 0 or 1", v);
        return -1;
      }
      cfg->quiet = (uint8_t)n;
    }
  }
  if (!cfg->id) {
    snprintf(err, err_size, "missing id=N (the module id)");
    return -1;
  }
  if (!have_mac) {
    static const uint8_t base[5] = {0x3A, 0x15, 0x02, 0x56, 0x44};
    memcpy(cfg->mac, base, 5);
    cfg->mac[5] = (uint8_t)(0x40 + cfg->id);
  }
  return 0;
}
