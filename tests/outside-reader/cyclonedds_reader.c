/* A Cyclone DDS reader of every yardmesh topic, written against docs/protocol.md and the
 * types idlc generates from idl/yard.idl, nothing else. It prints one line per sample it
 * decodes (the same format as fastdds_reader.cpp) until it has seen the final Tick and one
 * quiet second after it, or until its time is up.
 *
 *   cyclonedds-reader DOMAIN SECONDS     (CYCLONEDDS_URI picks the network profile)
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>

#include "dds/dds.h"
#include "yard.h"

enum { kTopics = 8, kBatch = 256 };

typedef void (*print_fn)(const void* sample);

static void print_run_config(const void* p) {
  const yard_RunConfig* s = p;
  printf("RunConfig run=%" PRIu64 " yard=%s hash=%" PRIu64 " seed=%" PRIu64 " policy=%u demand=%" PRIu32
         " window=%" PRId32 " capacity=%" PRIu32 " paced=%d\n",
         s->run_id, s->yard_name, s->yard_hash, s->seed, (unsigned)s->policy, s->demand, s->window_ticks,
         s->vehicle_capacity, (int)s->paced);
}

static void print_tick(const void* p) {
  const yard_Tick* s = p;
  printf("Tick run=%" PRIu64 " n=%" PRId32 " arrivals=%" PRIu32 " completions=%" PRIu32 " failures=%" PRIu32
         " expected=%" PRIu32 " final=%d stale=%" PRIu32 " stale_stations=%" PRIu32 "\n",
         s->run_id, s->number, s->arrivals, s->completions, s->failures, s->vehicles_expected, (int)s->final_tick,
         s->stale._length, s->stale_stations._length);
}

static void print_arrival(const void* p) {
  const yard_Arrival* s = p;
  printf("Arrival run=%" PRIu64 " v=%" PRIu32 " t=%" PRId32 " charge=%" PRId32 " trust=%" PRId32 "\n", s->run_id,
         s->vehicle, s->tick_number, s->charge_need, s->trust_micro);
}

static void print_task_completion(const void* p) {
  const yard_TaskCompletion* s = p;
  printf("TaskCompletion run=%" PRIu64 " v=%" PRIu32 " station=%u t=%" PRId32 "\n", s->run_id, s->vehicle,
         (unsigned)s->station, s->tick_number);
}

static void print_inspection_failure(const void* p) {
  const yard_InspectionFailure* s = p;
  printf("InspectionFailure run=%" PRIu64 " v=%" PRIu32 " station=%u t=%" PRId32 "\n", s->run_id, s->vehicle,
         (unsigned)s->station, s->tick_number);
}

static void print_vehicle_state(const yard_VehicleState* s) {
  printf("VehicleState run=%" PRIu64 " v=%" PRIu32 " t=%" PRId32
         " cell=%d,%d status=%u station=%u bay=%d"
         " remaining=%u completed=%u charge=%" PRId32 " assignment=%u path=%" PRIu32,
         s->run_id, s->vehicle, s->tick_number, s->position.x, s->position.y, (unsigned)s->status, (unsigned)s->station,
         s->bay, (unsigned)s->remaining, (unsigned)s->completed, s->charge_remaining, (unsigned)s->assignment,
         s->path._length);
  for (uint32_t i = 0; i < s->path._length; ++i)
    printf("%s%d,%d", i ? ";" : ":", s->path._buffer[i].x, s->path._buffer[i].y);
  printf(" priority=%" PRId64 " plan=%" PRIu64 "\n", s->priority_micro, s->plan_hash);
}

static void print_participant_status(const void* p) {
  const yard_ParticipantStatus* s = p;
  printf("ParticipantStatus run=%" PRIu64 " name=%s role=%u first=%" PRIu32 " last=%" PRIu32 " t=%" PRId32 "\n",
         s->run_id, s->name, (unsigned)s->role, s->first_vehicle, s->last_vehicle, s->tick_number);
}

/* A batch prints as its states, one line each, then its report. */
static void print_vehicle_states(const void* p) {
  const yard_VehicleStates* batch = p;
  for (uint32_t i = 0; i < batch->states._length; ++i) print_vehicle_state(&batch->states._buffer[i]);
  for (uint32_t i = 0; i < batch->report._length; ++i) print_participant_status(&batch->report._buffer[i]);
}

static void print_station_status(const yard_StationStatus* s) {
  printf("StationStatus run=%" PRIu64 " s=%u t=%" PRId32 " capacity=%u occupants=", s->run_id, (unsigned)s->station,
         s->tick_number, (unsigned)s->capacity);
  for (uint32_t i = 0; i < s->occupants._length; ++i)
    printf("%s%" PRIu32 "@%d", i ? ";" : "", s->occupants._buffer[i].vehicle, s->occupants._buffer[i].bay);
  printf(" admitted=");
  for (uint32_t i = 0; i < s->admitted._length; ++i)
    printf("%s%" PRIu32 "@%d", i ? ";" : "", s->admitted._buffer[i].vehicle, s->admitted._buffer[i].bay);
  printf("\n");
}

static void print_station_statuses(const void* p) {
  const yard_StationStatuses* batch = p;
  for (uint32_t i = 0; i < batch->statuses._length; ++i) print_station_status(&batch->statuses._buffer[i]);
  for (uint32_t i = 0; i < batch->report._length; ++i) print_participant_status(&batch->report._buffer[i]);
}

struct topic {
  const char* name;
  const dds_topic_descriptor_t* type;
  int transient_local; /* the durability docs/protocol.md gives the topic's writers */
  print_fn print;
  dds_entity_t reader;
  long count;
};

static int fail(const char* what, dds_return_t rc) {
  fprintf(stderr, "cyclonedds-reader: %s: %s\n", what, dds_strretcode(rc));
  return 1;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: cyclonedds-reader DOMAIN SECONDS\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)strtoul(argv[1], NULL, 10);
  const dds_time_t deadline = dds_time() + DDS_SECS(strtol(argv[2], NULL, 10));
  struct topic topics[kTopics] = {
      {"RunConfig", &yard_RunConfig_desc, 1, print_run_config, 0, 0},
      {"Tick", &yard_Tick_desc, 0, print_tick, 0, 0},
      {"Arrival", &yard_Arrival_desc, 0, print_arrival, 0, 0},
      {"TaskCompletion", &yard_TaskCompletion_desc, 0, print_task_completion, 0, 0},
      {"InspectionFailure", &yard_InspectionFailure_desc, 0, print_inspection_failure, 0, 0},
      {"VehicleStates", &yard_VehicleStates_desc, 1, print_vehicle_states, 0, 0},
      {"StationStatuses", &yard_StationStatuses_desc, 1, print_station_statuses, 0, 0},
      {"ParticipantStatus", &yard_ParticipantStatus_desc, 1, print_participant_status, 0, 0},
  };
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) return fail("create participant", participant);
  const dds_entity_t waitset = dds_create_waitset(participant);
  for (int i = 0; i < kTopics; ++i) {
    const dds_entity_t topic = dds_create_topic(participant, topics[i].type, topics[i].name, NULL, NULL);
    if (topic < 0) return fail(topics[i].name, topic);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(qos, topics[i].transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    topics[i].reader = dds_create_reader(participant, topic, qos, NULL);
    dds_delete_qos(qos);
    if (topics[i].reader < 0) return fail(topics[i].name, topics[i].reader);
    const dds_entity_t condition = dds_create_readcondition(topics[i].reader, DDS_ANY_STATE);
    dds_waitset_attach(waitset, condition, topics[i].reader);
  }
  fprintf(stderr, "cyclonedds-reader: reading domain %u\n", (unsigned)domain);

  dds_time_t quiet_until = 0; /* set once the final Tick is seen */
  for (;;) {
    const dds_time_t now = dds_time();
    if (now > deadline) {
      fprintf(stderr, "cyclonedds-reader: no final tick before the time was up\n");
      break;
    }
    if (quiet_until != 0 && now > quiet_until) break;
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(100));
    for (int i = 0; i < kTopics; ++i) {
      void* samples[kBatch] = {NULL};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(topics[i].reader, samples, infos, kBatch, kBatch);
      if (n < 0) return fail("take", n);
      for (dds_return_t k = 0; k < n; ++k) {
        if (!infos[k].valid_data) continue;
        topics[i].print(samples[k]);
        ++topics[i].count;
        if (i == 1 && ((const yard_Tick*)samples[k])->final_tick) quiet_until = dds_time() + DDS_SECS(1);
      }
      if (n > 0) dds_return_loan(topics[i].reader, samples, n);
    }
  }
  for (int i = 0; i < kTopics; ++i) fprintf(stderr, "cyclonedds-reader: %s %ld\n", topics[i].name, topics[i].count);
  dds_delete(participant);
  return quiet_until != 0 ? 0 : 1;
}
