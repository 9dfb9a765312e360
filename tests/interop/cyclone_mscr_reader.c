/* covernet-cyclone-mscr-reader: reads covernet/mscr_status with Eclipse Cyclone
 * DDS (no covernet code: the type comes from Cyclone's idlc run on
 * idl/covernet.idl), with the QoS covernet's ground station writes it with
 * (reliable, transient local, XCDR1), and prints every sample as a row of
 * the mission's mscr.csv ("t,mscr,r1..rN,delivered", its number formats)
 * until SIGTERM or SIGINT.
 * Usage: covernet-cyclone-mscr-reader DOMAIN. Discovery settings come from
 * $CYCLONEDDS_URI (tests/interop/cyclonedds-localhost.xml). */
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "covernet.h"
#include "dds/dds.h"

static volatile sig_atomic_t stop = 0;
static void on_signal(int sig) {
  (void)sig;
  stop = 1;
}

static dds_qos_t* mscr_status_qos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

static int print_samples(dds_entity_t reader) {
  void* samples[16] = {0};
  dds_sample_info_t infos[16];
  const dds_return_t n = dds_take(reader, samples, infos, 16, 16);
  if (n < 0) {
    fprintf(stderr, "cyclone-mscr-reader: dds_take: %s\n", dds_strretcode(-n));
    return -1;
  }
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const covernet_msg_MscrStatus* s = samples[i];
    printf("%.3f,%.9f", s->sim_time, s->mscr);
    for (uint32_t r = 0; r < s->level_ratios._length; ++r) printf(",%.9f", s->level_ratios._buffer[r]);
    printf(",%llu\n", (unsigned long long)s->delivered);
  }
  fflush(stdout);
  dds_return_loan(reader, samples, n);
  return 0;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s DOMAIN\n", argv[0]);
    return 2;
  }
  char* end = NULL;
  const long domain = strtol(argv[1], &end, 10);
  if (*argv[1] == '\0' || *end != '\0' || domain < 0 || domain > 232) {
    fprintf(stderr, "cyclone-mscr-reader: DOMAIN must be 0-232, not '%s'\n", argv[1]);
    return 2;
  }
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone-mscr-reader: dds_create_participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  const dds_entity_t topic =
      dds_create_topic(participant, &covernet_msg_MscrStatus_desc, "covernet/mscr_status", NULL, NULL);
  dds_qos_t* qos = mscr_status_qos();
  const dds_entity_t reader = topic < 0 ? topic : dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "cyclone-mscr-reader: cannot read covernet/mscr_status: %s\n", dds_strretcode(-reader));
    dds_delete(participant);
    return 1;
  }
  const dds_entity_t waitset = dds_create_waitset(participant);
  const dds_entity_t readable = dds_create_readcondition(reader, DDS_ANY_STATE);
  dds_waitset_attach(waitset, readable, reader);
  fprintf(stderr, "cyclone-mscr-reader: reading covernet/mscr_status on domain %ld\n", domain);
  int status = 0;
  while (!stop && status == 0) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(100));
    status = print_samples(reader);
  }
  dds_delete(participant);
  return status == 0 ? 0 : 1;
}
