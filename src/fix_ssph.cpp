// SPDX-License-Identifier: GPL-2.0-only
/* ----------------------------------------------------------------------
   SSPH plugin: fix ssph -- per-atom SPH state and its time integration
------------------------------------------------------------------------- */

#include "fix_ssph.h"
#include "ssph_cite.h"

#include "compute_ssph_gradient.h"
#include "pair_ssph.h"
#include "ssph_threads.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include "physics/eos.h"
#include "physics/material.h"
#include "physics/nonlocal.h"
#include "physics/yield.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// what a force's heat owes an atom over its second half step (fix_ssph.h,
// heat_kept): its share h of the pairs' heat power (column 6 of the pair's
// dissipative forces fd) and its own viscous force with the velocity w it took
inline double heat_to_keep(const double *fd, const double *w)
{
  return fd[6] + fd[0] * w[0] + fd[1] * w[1] + fd[2] * w[2];
}
}    // namespace

FixSSPH::FixSSPH(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), gradient(nullptr), dtv(0.0), dtf(0.0), strain_rate_max(0.0),
    strain_rate_tag(0), pair(nullptr), warned_plastic(false), warned_skin(false),
    warned_rebuild(false), rebuilds_in_row(0)
{
  ssph_cite::add(lmp, ssph_cite::method);
  if (narg > 3) error->all(FLERR, 3, "Illegal fix ssph command: unknown keyword {}", arg[3]);

  time_integrate = 1;
  restart_peratom = 1;
  restart_global = 1;
  vector_flag = 1;
  global_freq = 1;
  extvector = 1;
  ledger_names = {"heat", "art", "stress_rate"};
  const auto processes = ssph::ledger_processes();
  for (const auto &p : processes) ledger_names.push_back(p.name);
  energy_local.assign(ledger_names.size(), 0.0);
  size_vector = V_FIXED + std::max(0, static_cast<int>(processes.size()) - 3);
  softened = 0.0;
  stiffness = 1.0;
  create_attribute = 1;
  comm_forward = 2;    // (the non-local pass: an atom's local value and its volume)

  // persistent state: the restart record holds the RESTART arrays in this
  // order, its layout (names and widths) in the global record.  The history
  // of the EOS, the per-atom work of each process and the state of the stress
  // models are there only while the scene has a use for them (init).
  using P = SSPHPerAtom;
  using Out = P::Output;
  const Out stress{{"sxx", "syy", "szz", "sxy", "sxz", "syz"}, "Pa"};
  peratom.add(rho, "ssph:rho", P::EXCHANGE | P::RESTART, 0.0, {{"rho"}, "kg/m^3"});
  peratom.add(S, 6, "ssph:S", P::EXCHANGE | P::RESTART, 0.0, stress);
  peratom.add(eos, std::max(1, ssph::max_history_width()), "ssph:eos", P::EXCHANGE | P::RESTART);
  peratom.add(energy, "ssph:e", P::EXCHANGE | P::RESTART, 0.0, {{"eint"}, "J/kg"});
  peratom.add(heat_due, "ssph:heat_due", P::EXCHANGE | P::RESTART);
  peratom.add(heat_kept, "ssph:heat_kept", P::EXCHANGE | P::RESTART);
  peratom.add(fsave, 3, "ssph:fsave", P::EXCHANGE | P::RESTART);
  peratom.add(vsave, 3, "ssph:vsave", P::EXCHANGE | P::RESTART);
  peratom.add(fdsave, 6, "ssph:fdsave", P::EXCHANGE | P::RESTART);
  peratom.add(saved, "ssph:saved", P::EXCHANGE | P::RESTART);
  work.assign(processes.size(), nullptr);
  for (std::size_t k = 0; k < processes.size(); k++)
    peratom.add(work[k], "ssph:w_" + processes[k].name, P::EXCHANGE | P::RESTART, 0.0,
                {{processes[k].per_atom}, "J"});
  model_state.reserve(ssph::laws().size());    // (the table holds references to its elements)
  for (const auto &law : ssph::laws())
    if (law.kind == ssph::LawKind::STRESS_MODEL && !law.history.empty()) {
      model_state.push_back(nullptr);
      Out names;
      for (const auto &q : law.history) {
        names.names.push_back(q.name);
        names.units.push_back(q.unit);
      }
      peratom.add(model_state.back(), law.history.size(), "ssph:" + law.name,
                  law.history[0].restart ? P::EXCHANGE | P::RESTART : P::EXCHANGE,
                  law.history[0].init, names);
    }
  // per step: live from post_integrate (before the exchange) to the force evaluation
  peratom.add(v_chord, 3, "ssph:w", P::EXCHANGE);
  peratom.add(half_move, 3, "ssph:half_move", P::EXCHANGE);
  peratom.add(xprev, 3, "ssph:xprev", P::KEEP);
  // the state update's results for the owned atoms (pair ssph communicates
  // what its force pass reads of them in its own record)
  peratom.add(fstress, 9, "ssph:fstress", 0);
  // (the pressure of the last step also starts the trapezoid of the next
  // step's irreversible work of the EOS: it stays with its atom)
  peratom.add(pressure, "ssph:pressure", P::EXCHANGE, 0.0, {{"pressure"}, "Pa"});
  peratom.add(cs, "ssph:cs", 0, 0.0, {{"cs"}, "m/s"});
  peratom.add(cl, "ssph:cl", 0, 0.0, {{"cl"}, "m/s"});
  peratom.add(drho, "ssph:drho", 0, 0.0, {{"drho"}, "kg/(m^3 s)"});
  peratom.add(dS, 6, "ssph:dS", 0, 0.0, {{"dsxx", "dsyy", "dszz", "dsxy", "dsxz", "dsyz"}, "Pa/s"});
  peratom.add(correction_rank, "ssph:correction_rank", 0, 0.0, {{"crank"}, ""});
  peratom.add(power, "ssph:power", 0, 0.0, {{"power"}, "W"});
  peratom.add(R, 6, "ssph:R", 0, 0.0, {{"rxx", "ryy", "rzz", "rxy", "rxz", "ryz"}, "m^5/(kg s^2)"});
  peratom.add(Rf, 9, "ssph:Rf", 0);
  // (switched on at init by the scene's laws and faces)
  for (std::size_t k = 0; k < processes.size(); k++)
    peratom.use("ssph:w_" + processes[k].name, false, memory);
  for (const auto &law : ssph::laws())
    if (law.kind == ssph::LawKind::STRESS_MODEL && !law.history.empty())
      peratom.use("ssph:" + law.name, false, memory);
  peratom.use("ssph:eos", false, memory);
  peratom.use("ssph:e", false, memory);
  peratom.use("ssph:heat_due", false, memory);
  peratom.use("ssph:heat_kept", false, memory);

  FixSSPH::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixSSPH::set_arrays(i);
}

// the gradient pass is an internal compute of the fix (as fix rheo's)
void FixSSPH::post_constructor()
{
  gradient_id = std::string(id) + "_gradient";
  gradient = dynamic_cast<ComputeSSPHGradient *>(
      modify->add_compute(gradient_id + " all ssph/gradient " + std::string(id)));
}

FixSSPH::~FixSSPH()
{
  if (gradient && modify->get_compute_by_id(gradient_id)) modify->delete_compute(gradient_id);
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  peratom.destroy(memory);
}

int FixSSPH::setmask()
{
  return INITIAL_INTEGRATE | POST_INTEGRATE | PRE_NEIGHBOR | PRE_FORCE | POST_FORCE | FINAL_INTEGRATE;
}

void FixSSPH::setup_pre_neighbor()
{
  list_builds++;
}

void FixSSPH::pre_neighbor()
{
  list_builds++;
}

void FixSSPH::init()
{
  if (modify->get_fix_by_style("^ssph$").size() > 1)
    error->all(FLERR, Error::NOLASTLINE, "There must be only one fix ssph");
  if (!force->pair || !force->pair_match("^ssph", 0))
    error->all(FLERR, Error::NOLASTLINE, "Fix ssph requires pair style ssph");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, Error::NOLASTLINE, "Fix ssph does not support run_style respa");
  // a ghost's chord velocity and mid-step position are its owner's; across a
  // periodic boundary that moves they would miss the box's own motion
  if (!modify->get_fix_by_style("^deform").empty())
    error->all(FLERR, Error::NOLASTLINE,
               "Fix ssph does not support fix deform (a ghost's motion across a moving periodic "
               "boundary would miss the box's rate); move the walls with fix move instead");
  if (update->whichflag == 2)
    error->all(FLERR, Error::NOLASTLINE,
               "Fix ssph does not support minimize (it integrates a dynamic run)");
  gradient = dynamic_cast<ComputeSSPHGradient *>(modify->get_compute_by_id(gradient_id));
  if (!gradient)
    error->all(FLERR, Error::NOLASTLINE, "Fix ssph {}: its compute {} was deleted", id,
               gradient_id);
  pair = dynamic_cast<PairSSPH *>(force->pair_match("^ssph", 0));
  const SSPHModel &m = *model();
  choose_state();
  const double s = m.scheme.sound_speed * m.scheme.sound_speed;
  if (s != stiffness) change_stiffness(s);
  peratom.use("ssph:R", m.plan.artificial, memory);
  peratom.use("ssph:Rf", m.plan.artificial, memory);
  warn_scene();
  reset_dt();

  // a non-local stress model: a full list of the pairs within its radius,
  // and ghosts as far (the pair's own reach may be shorter)
  nonlocal_stage_of.assign(m.materials.size(), -1);
  nonlocal_cut = 0.0;
  for (std::size_t k = 0; k < m.materials.size(); k++)
    for (std::size_t s = 0; s < stages_of[k].size(); s++)
      if (stages_of[k][s].model->nonlocal_radius() > 0.0) {
        nonlocal_stage_of[k] = static_cast<int>(s);
        nonlocal_cut = std::max(nonlocal_cut, stages_of[k][s].model->nonlocal_radius());
      }
  if (nonlocal_cut > 0.0) {
    if (comm->mode != Comm::SINGLE)
      error->all(FLERR, Error::NOLASTLINE,
                 "Fix ssph: a non-local fracture (nonlocal_radius) needs comm_modify mode single");
    const double reach = nonlocal_cut + neighbor->skin;
    neighbor->add_request(this, NeighConst::REQ_FULL)->set_cutoff(nonlocal_cut);    // (LAMMPS adds the skin)
    if (reach > force->pair->cutforce + neighbor->skin && reach > comm->cutghostuser) {
      comm->cutghostuser = reach;
      if (comm->me == 0)
        utils::logmesg(lmp, "Fix ssph: communication cutoff raised to {:.8g} (nonlocal_radius {:.8g} and the skin)\n",
                       reach, nonlocal_cut);
    }
  }
}

void FixSSPH::init_list(int, NeighList *ptr)
{
  nonlocal_list = ptr;
}

// The laws of the scene, one line: each material's EOS and strength, and the
// stress models' faces -- written into restart files, compared on reading.
std::string FixSSPH::scene_laws() const
{
  std::string s;
  for (const auto &mat : model()->materials)
    s += (s.empty() ? "" : "; ") + mat.name + ": eos " + mat.eos_law->name +
        (mat.strength_law ? ", strength " + mat.strength_law->name : std::string()) +
        (mat.fracture_law ? ", fracture " + mat.fracture_law->name : std::string());
  for (const auto &f : faces_of_laws) s += "; " + f;
  return s;
}

// At init, from the materials and the faces: the stress chain of each
// material, and which per-atom arrays the scene uses -- the EOS history as
// wide as its widest law's, the work of its laws' processes, the state of its
// stress models.  An array that comes (back) starts at its initial values:
// the owned atoms at the initial history of their material's EOS.
void FixSSPH::choose_state()
{
  const SSPHModel &m = *model();
  const auto ledger = ssph::ledger_processes();
  auto tally_of = [&](const std::string &process) {
    for (std::size_t k = 0; k < ledger.size(); k++)
      if (ledger[k].name == process) return static_cast<int>(k);
    return -1;
  };
  std::vector<bool> tallied(ledger.size(), false);
  int width = 0;
  for (const auto &mat : m.materials) {
    width = std::max(width, mat.history_width());
    for (int k : mat.eos_tally) tallied[k] = true;
  }
  // a law's row among the stress models' states (model_state), -1: it has none
  auto state_row = [](const ssph::LawEntry &law) {
    int row = 0;
    for (const auto &e : ssph::laws()) {
      if (e.kind != ssph::LawKind::STRESS_MODEL || e.history.empty()) continue;
      if (&e == &law) return row;
      row++;
    }
    return -1;
  };
  auto add_stage = [&](std::size_t k, const Stage &st) {
    if (stages_of[k].size() == ssph::max_stress_stages)
      error->all(FLERR, Error::NOLASTLINE, "Fix ssph: material {} has more than {} stress models",
                 m.materials[k].name, ssph::max_stress_stages);
    stages_of[k].push_back(st);
  };
  // the faces, in the order they were defined, and the stages of each material
  stages_of.assign(m.materials.size(), {});
  faces_of_laws.clear();
  faces.clear();
  for (auto *ifix : modify->get_fix_list()) {
    auto *face = dynamic_cast<SSPHStressFace *>(ifix);
    if (!face) continue;
    const auto &law = face->stress_law();
    faces.emplace_back(ifix, face);
    faces_of_laws.push_back(std::string(ifix->style) + " " + ifix->id);
    const int tally = law.processes.empty() ? -1 : tally_of(law.processes[0].name);
    if (tally >= 0) tallied[tally] = true;
    const int state = state_row(law);
    for (std::size_t k = 0; k < m.materials.size(); k++)
      if (face->stress_model()->acts_on(m.materials[k])) add_stage(k, {face, face->stress_model(),
                                                                        face->stress_groupbit(), state, tally});
  }
  // then each material's own (its fracture model), on all its atoms
  for (std::size_t k = 0; k < m.materials.size(); k++) {
    const auto *law = m.materials[k].fracture_law;
    if (!law) continue;
    const int tally = law->processes.empty() ? -1 : tally_of(law->processes[0].name);
    if (tally >= 0) tallied[tally] = true;
    add_stage(k, {nullptr, m.materials[k].fracture.get(), 1, state_row(*law), tally});
  }
  // a stress model's state while a face or a material uses it
  for (const auto &e : ssph::laws())
    if (e.kind == ssph::LawKind::STRESS_MODEL && !e.history.empty()) {
      bool on = false;
      for (const auto &f : faces) on = on || &f.second->stress_law() == &e;
      for (const auto &mat : m.materials) on = on || mat.fracture_law == &e;
      peratom.use("ssph:" + e.name, on, memory);
    }
  // the atoms of each material and their volume m/rho0, over the ranks
  const std::size_t nm = m.materials.size();
  std::vector<double> mine(2 * nm, 0.0), all(2 * nm, 0.0);
  bool fractures = false;
  for (const auto &mat : m.materials) fractures = fractures || mat.fracture;
  if (fractures && !atom->tag_enable)
    error->all(FLERR, Error::NOLASTLINE,
               "Fix ssph: fracture draws each atom's flaws from its ID: the atoms need IDs (atom_modify id yes)");
  for (int i = 0; i < atom->nlocal; i++) {
    const int k = m.type2mat[atom->type[i]];
    if (k < 0) continue;
    mine[k] += 1.0;
    mine[nm + k] += (atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]]) / m.materials[k].rho0;
  }
  if (nm > 0) MPI_Allreduce(mine.data(), all.data(), 2 * nm, MPI_DOUBLE, MPI_SUM, world);
  population_of.assign(all.begin(), all.begin() + nm);
  volume_of.assign(all.begin() + nm, all.end());
  for (std::size_t k = 0; k < ledger.size(); k++)
    peratom.use("ssph:w_" + ledger[k].name, tallied[k], memory);
  peratom.use("ssph:e", m.plan.internal_energy, memory);
  peratom.use("ssph:heat_due", m.plan.internal_energy, memory);
  peratom.use("ssph:heat_kept", m.plan.internal_energy, memory);
  // the history: the owned atoms of a law wider than the columns kept start at its initial history
  const int kept = peratom.use("ssph:eos", width > 0, memory, width);
  if (kept >= 0 && width > 0)
    for (int i = 0; i < atom->nlocal; i++) {
      const ssph::Material *mat = m.material(atom->type[i]);
      if (mat && mat->history_width() > kept) mat->eos->init_state(eos[i]);
    }

  // the first init after read_restart: what the file held and the scene does not use, or
  // the reverse, and the laws of both (a file of 1.0.0 names neither: its layout is that
  // version's, with the EOS history and the plastic work where any rank's atoms had them)
  const bool named = !file_layout.empty();
  std::vector<SSPHPerAtom::Entry> legacy;
  if (legacy_file) {
    std::vector<int> had(1 + work.size(), 0), any(1 + work.size(), 0);
    had[0] = legacy_history ? 1 : 0;
    for (std::size_t k = 0; k < legacy_taken.size(); k++) had[1 + k] = legacy_taken[k];
    MPI_Allreduce(had.data(), any.data(), had.size(), MPI_INT, MPI_MAX, world);
    legacy = layout_of_1_0_0(any[0] != 0);
    for (std::size_t k = 0; k < work.size(); k++)    // (the works other styles' records held)
      if (any[1 + k]) legacy.push_back({"ssph:w_" + ledger_names[NFIXED + k], 1});
  }
  const auto &layout = named ? file_layout : legacy;
  if (file_version >= 0 && !layout.empty()) {
    std::string dropped, missing;
    peratom.compare_layout(layout, SSPHPerAtom::RESTART, dropped, missing);
    const std::string laws = scene_laws();
    // a material's history is of its EOS law: read as another law's it would be wrong
    bool history = false;
    for (const auto &e : layout) history = history || e.name == "ssph:eos";
    std::map<std::string, std::string> file_eos;    // material -> its EOS law in the file
    std::istringstream entries(file_laws);
    std::string entry;
    while (std::getline(entries, entry, ';')) {
      const auto colon = entry.find(": eos ");
      if (colon == std::string::npos) continue;
      const auto name = entry.substr(entry.find_first_not_of(' '), colon - entry.find_first_not_of(' '));
      file_eos[name] = entry.substr(colon + 6, entry.find(',', colon) - colon - 6);
    }
    for (const auto &mat : m.materials) {
      const auto it = file_eos.find(mat.name);
      if (it == file_eos.end() || it->second == mat.eos_law->name) continue;
      const auto *was = ssph::find_law(ssph::LawKind::EOS, it->second);
      const bool carried = mat.history_width() > 0 || !was || !was->history.empty();
      if (history && carried)
        error->all(FLERR, Error::NOLASTLINE,
                   "Fix ssph: the restart file's material {} has eos {}, this scene's eos {}: the "
                   "history its atoms carry is of the other law (the file's laws: {})",
                   mat.name, it->second, mat.eos_law->name, file_laws);
    }
    const std::string what = (dropped.empty() ? "" : " not read:" + dropped) +
        (missing.empty() ? "" : "; not in the file, started at their initial values:" + missing);
    if ((!what.empty() || (named && laws != file_laws)) && comm->me == 0)
      utils::logmesg(lmp, "Fix ssph: the restart file's laws ({}) and this scene's ({}) differ:{}\n",
                     named ? file_laws : "SSPH " + version_name(file_version) + " names none", laws, what);
    file_layout.clear();
    legacy_file = legacy_history = false;
    legacy_taken.clear();
  }
}

// A per-atom work of a process that another style's restart record held
// (fix ssph/vonmises's plastic work in files of SSPH 1.0.0): it joins the
// atom's work and this rank's tally of the process.
void FixSSPH::take_work(const std::string &process, int i, double w)
{
  if (!legacy_file) return;    // (this fix did not read the file's records: its atoms start afresh)
  for (std::size_t k = NFIXED; k < ledger_names.size(); k++)
    if (ledger_names[k] == process) {
      const std::string name = "ssph:w_" + process;
      if (!peratom.on(name)) peratom.use(name, true, memory);
      // (set, not added: the record may be handed over again, to a fix defined anew)
      energy_local[k] += w - work[k - NFIXED][i];
      work[k - NFIXED][i] = w;
      legacy_taken.resize(work.size(), 0);
      legacy_taken[k - NFIXED] = 1;
      return;
    }
}

// The moduli changed since the state was made (pair_style ssph sound_speed
// given again between runs): the strains are kept and the stresses follow the
// new moduli -- the deviatoric stress scales with them, the pressure follows
// from rho and the EOS history -- so the stored elastic energy scales by the
// same ratio (each EOS's energy is linear in its modulus); what it loses is
// tallied.  The forces of the last step are not carried over (setup).
void FixSSPH::change_stiffness(double to)
{
  const double ratio = to / stiffness;
  // stiffer: a porous state's stresses would leave its strengths, and the EOS
  // would move its history at the set-up, where no work is tallied
  for (const auto &mat : model()->materials)
    if (ratio > 1.0 && mat.eos->dissipative())
      error->all(
          FLERR, Error::NOLASTLINE,
          "Fix ssph: pair style ssph sound_speed {:.6g} is above the {:.6g} the state of the "
          "porous material {} was made with (not supported: a porous state cannot be made "
          "stiffer)",
          std::sqrt(to), std::sqrt(stiffness), mat.name);
  const SSPHModel &m = *model();
  // (a state of the internal energy that holds work: what the old moduli did is in e)
  int worked = 0, any = 0;
  for (int i = 0; energy && i < atom->nlocal; i++) {
    const ssph::Material *mat = m.material(atom->type[i]);
    if (mat && mat->eos->internal_energy() && (energy[i] != 0.0 || heat_due[i] != 0.0)) worked = 1;
  }
  MPI_Allreduce(&worked, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    for (const auto &mat : m.materials)
      if (mat.eos->internal_energy())
        error->all(FLERR, Error::NOLASTLINE,
                   "Fix ssph: pair style ssph sound_speed {:.6g} differs from the {:.6g} the state of material {} "
                   "was made with (not supported: its internal energy holds the work of the moduli it had)",
                   std::sqrt(to), std::sqrt(stiffness), mat.name);
  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < 6; k++) S[i][k] *= ratio;
    saved[i] = 0;
    const int mat = m.type2mat[atom->type[i]];
    if (mat >= 0 && mat < static_cast<int>(stages_of.size()))
      for (const auto &st : stages_of[mat])
        if (st.state >= 0 && model_state[st.state]) st.model->scale_moduli(model_state[st.state][i], ratio);
  }
  stiffness = to;
  double e[3];
  state_energies(e);
  softened += (e[1] + e[2]) * (1.0 / ratio - 1.0);
}

const SSPHModel *FixSSPH::model() const
{
  // the pair of the last init (the dynamic_cast only when the pair style was set anew since)
  Pair *current = force->pair_match("^ssph", 0);
  auto *p = current == static_cast<Pair *>(pair) ? pair : dynamic_cast<PairSSPH *>(current);
  if (!p || !p->model())
    error->all(FLERR, Error::NOLASTLINE,
               "Fix ssph energies or state are used before a run set up pair style ssph "
               "(fix {})",
               id);
  return p->model();
}

// WARNINGs (once) for a scene that misses what its materials need or whose
// neighbour skin cannot keep the lists for more than a step.
void FixSSPH::warn_scene()
{
  const SSPHModel &m = *model();
  double hmin = 0.0;
  for (int t = 1; t <= atom->ntypes; t++)
    if (m.type2mat[t] >= 0 && (hmin == 0.0 || m.h[t] < hmin)) hmin = m.h[t];
  if (!warned_skin && comm->me == 0 && neighbor->skin < 0.1 * hmin) {
    error->warning(
        FLERR,
        "Fix ssph: the neighbor skin {} is tiny against the smoothing length h = {} "
        "(kernel support {}): the lists are rebuilt nearly every step; a skin of about 0.2 h is "
        "typical",
        neighbor->skin, hmin, 2.0 * hmin);
    warned_skin = true;
  }
  if (warned_plastic) return;
  // atoms of a material with a yield strength in no group of a face whose
  // model acts on it, per material; per face, its atoms and those it acts on
  const int nm = m.materials.size(), nf = faces.size();
  std::vector<int> count(nm + 2 * nf, 0), all(nm + 2 * nf, 0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int k = m.type2mat[atom->type[i]];
    bool staged = false;
    if (k >= 0)
      for (const auto &st : stages_of[k])
        staged = staged || (st.face && (atom->mask[i] & st.groupbit));
    if (k >= 0 && m.materials[k].yields() && !staged) count[k]++;
    for (int f = 0; f < nf; f++)
      if (atom->mask[i] & faces[f].second->stress_groupbit()) {
        count[nm + 2 * f]++;
        if (k >= 0 && faces[f].second->stress_model()->acts_on(m.materials[k]))
          count[nm + 2 * f + 1]++;
      }
  }
  MPI_Allreduce(count.data(), all.data(), nm + 2 * nf, MPI_INT, MPI_SUM, world);
  for (int k = 0; k < nm; k++)
    if (all[k] > 0) {
      if (comm->me == 0)
        error->warning(
            FLERR,
            "Fix ssph: material {} has a yield strength, but {} of its atoms are in "
            "no plasticity fix (fix ssph/vonmises): they stay elastic at any stress",
            m.materials[k].name, all[k]);
      warned_plastic = true;
    }
  for (int f = 0; f < nf; f++)
    if (all[nm + 2 * f] > 0 && all[nm + 2 * f + 1] == 0) {
      const Fix *fix = faces[f].first;
      if (comm->me == 0)
        error->warning(FLERR,
                       "Fix {} {}: no atom of group {} has a material it acts on (a material "
                       "with a strength law): the fix does nothing",
                       fix->id, fix->style, group->names[fix->igroup]);
      warned_plastic = true;
    }
}

void FixSSPH::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

// The setup force evaluation sees the state of step n as it is: the update
// computes rates from v for output, but advances nothing.
void FixSSPH::setup_pre_force(int)
{
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) {
      v_chord[i][k] = v[i][k];
      half_move[i][k] = 0.0;
    }
  step(0.0);
  gradient->check_neighbours();
  gradient->check_masses(rho);
}

void FixSSPH::pre_force(int)
{
  step(dtv);
}

// The step before the forces: the gradient pass, then each owned atom's
// state update (threads: each a share of the atoms and its own tally).
void FixSSPH::step(double dt)
{
  // lists rebuilt on every step for long: the skin is too small for the motion
  rebuilds_in_row = neighbor->ago == 0 ? rebuilds_in_row + 1 : 0;
  if (rebuilds_in_row == 100 && !warned_rebuild) {
    if (comm->me == 0)
      error->warning(
          FLERR,
          "Fix ssph: the neighbor lists were rebuilt on each of the last 100 steps; "
          "the skin {} is small for the distance the particles move per step",
          neighbor->skin);
    warned_rebuild = true;
  }
  // atoms new to the fix start at the rest state of their material
  const SSPHModel &m = *pair->model();
  for (int i = 0; i < atom->nlocal; i++) {
    const ssph::Material *mat = m.material(atom->type[i]);
    if (rho[i] <= 0.0 && mat) {
      rho[i] = mat->rho0;
      if (eos) mat->eos->init_state(eos[i]);
      if (energy) energy[i] = heat_due[i] = heat_kept[i] = 0.0;
    }
  }
  gradient->compute_peratom();

  const int nthreads = std::max(1, comm->nthreads);
  std::vector<Tally> tally(nthreads);
  for (auto &t : tally) t.energy.assign(energy_local.size(), 0.0);
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static, 1)
#endif
  for (int t = 0; t < nthreads; t++) {
    int from, to;
    SSPHThreads::share(atom->nlocal, nthreads, t, from, to);
    update_atoms(from, to, dt, tally[t]);
  }
  for (int t = 1; t < nthreads; t++) tally[0].add(tally[t]);
  if (tally[0].invalid >= 0)
    stop_invalid(tally[0].invalid, tally[0].invalid_what, tally[0].invalid_value);
  strain_rate_max = tally[0].max_strain_rate;
  strain_rate_tag = tally[0].max_strain_rate_atom;
  for (std::size_t k = 0; k < energy_local.size(); k++) energy_local[k] += tally[0].energy[k];
  if (nonlocal_cut > 0.0) average_nonlocal(dt);
}

// The non-local average of each atom of a non-local material over the atoms
// of its material within the radius (physics/nonlocal.h), of the state the
// step left, into the atom's state (with its rate over the step of length dt)
void FixSSPH::average_nonlocal(double dt)
{
  const SSPHModel &m = *pair->model();
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  nonlocal_value.assign(2 * static_cast<std::size_t>(nlocal + atom->nghost), 0.0);
  for (int i = 0; i < nlocal; i++) {
    const int k = m.type2mat[type[i]];
    if (k < 0 || nonlocal_stage_of[k] < 0) continue;
    const ssph::StressModel &model = *stages_of[k][nonlocal_stage_of[k]].model;
    nonlocal_value[2 * i] = model.nonlocal_source(m.materials[k], rho[i], pressure[i], S[i]);
    nonlocal_value[2 * i + 1] = (atom->rmass ? atom->rmass[i] : atom->mass[type[i]]) / rho[i];
  }
  comm->forward_comm(this);
  double **x = atom->x;
  SSPHThreads::each_atom(nlocal, std::max(1, comm->nthreads), [&](int i) {
    const int k = m.type2mat[type[i]];
    if (k < 0 || nonlocal_stage_of[k] < 0) return true;
    const Stage &st = stages_of[k][nonlocal_stage_of[k]];
    const double R2 = st.model->nonlocal_radius() * st.model->nonlocal_radius();
    ssph::NonlocalAverage a;
    a.add(0.0, R2, nonlocal_value[2 * i + 1], nonlocal_value[2 * i]);
    const int *jlist = nonlocal_list->firstneigh[i];
    for (int jj = 0; jj < nonlocal_list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (m.type2mat[type[j]] != k) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      a.add(dx * dx + dy * dy + dz * dz, R2, nonlocal_value[2 * j + 1], nonlocal_value[2 * j]);
    }
    st.model->take_nonlocal(model_state[st.state][i], a.value(), dt);
    return true;
  });
}

int FixSSPH::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int k = 0;
  for (int i = 0; i < n; i++) {
    buf[k++] = nonlocal_value[2 * list[i]];
    buf[k++] = nonlocal_value[2 * list[i] + 1];
  }
  return k;
}

void FixSSPH::unpack_forward_comm(int n, int first, double *buf)
{
  int k = 0;
  for (int i = first; i < first + n; i++) {
    nonlocal_value[2 * i] = buf[k++];
    nonlocal_value[2 * i + 1] = buf[k++];
  }
}

void FixSSPH::Tally::add(const Tally &o)
{
  for (std::size_t k = 0; k < energy.size(); k++) energy[k] += o.energy[k];
  if (o.max_strain_rate > max_strain_rate) {
    max_strain_rate = o.max_strain_rate;
    max_strain_rate_atom = o.max_strain_rate_atom;
  }
  if (invalid < 0 && o.invalid >= 0) {
    invalid = o.invalid;
    invalid_what = o.invalid_what;
    invalid_value = o.invalid_value;
  }
}

// the update of owned atoms [from, to) (physics/state_update.h) into the arrays of the fix
void FixSSPH::update_atoms(int from, int to, double dt, Tally &tally)
{
  const SSPHModel &m = *pair->model();
  const int *type = atom->type;
  const int *mask = atom->mask;
  ssph::StressStage chain[ssph::max_stress_stages];
  int tally_of[ssph::max_stress_stages];
  double *stage_work[ssph::max_stress_stages];
  for (int i = from; i < to; i++) {
    const ssph::Material *mat = m.material(type[i]);
    if (!mat) {
      if (R)
        for (int k = 0; k < 6; k++) R[i][k] = 0.0;
      if (Rf)
        for (int k = 0; k < 9; k++) Rf[i][k] = 0.0;
      continue;
    }
    const double mi = atom->rmass ? atom->rmass[i] : atom->mass[type[i]];
    // the atom's chain: the stages of its material whose face's group holds it
    const int kmat = m.type2mat[type[i]];
    int length = 0;
    for (const auto &st : stages_of[kmat])
      if (mask[i] & st.groupbit) {
        chain[length] = {st.model, st.state >= 0 ? model_state[st.state][i] : nullptr};
        tally_of[length] = st.tally;
        stage_work[length] = st.tally >= 0 ? work[st.tally] : nullptr;
        length++;
      }
    ssph::AtomStep in;
    in.mat = mat;
    in.mass = mi;
    in.sums = gradient->sums[i];
    in.moments = gradient->moments ? gradient->moments[i] : nullptr;
    in.rho = rho[i];
    in.pressure = pressure[i];
    in.S = S[i];
    in.eos = eos ? eos[i] : nullptr;
    in.chain = chain;
    in.chain_length = length;
    in.id = atom->tag[i];
    in.population = population_of[kmat];
    in.material_volume = volume_of[kmat];
    const bool energetic = energy && mat->eos->internal_energy();
    if (energetic) {
      in.energy = energy[i];
      in.heat = dt > 0.0 ? heat_due[i] : 0.0;
    }
    ssph::AtomUpdate u;
    m.update(m.scheme, m.plan, m.dim, dt, in, u);
    if (u.invalid) {    // (the run stops at this step: nothing of it is kept)
      if (tally.invalid < 0) {
        tally.invalid = i;
        tally.invalid_what = u.invalid;
        tally.invalid_value = u.invalid_value;
      }
      continue;
    }
    rho[i] = u.rho;
    drho[i] = u.drho;
    pressure[i] = u.p;
    cs[i] = u.cs;
    cl[i] = u.cl;
    correction_rank[i] = u.correction_rank;
    power[i] = u.power;
    for (int k = 0; k < 6; k++) {
      S[i][k] = u.S[k];
      dS[i][k] = u.dS[k];
    }
    for (int k = 0; k < 9; k++) fstress[i][k] = u.F[k];
    if (R) {
      for (int k = 0; k < 6; k++) R[i][k] = u.R[k];
      for (int k = 0; k < 9; k++) Rf[i][k] = u.Rf[k];
    }
    if (u.eos_process != ssph::Eos::NONE) {
      const int slot = mat->eos_tally[u.eos_process];
      work[slot][i] += u.work_eos;
      tally.energy[NFIXED + slot] += u.work_eos;
    }
    // (the internal energy holds the work of its atoms' processes and their heat:
    // the per-atom works are kept, the tallies of the ledger are not theirs)
    for (int k = 0; k < length; k++)
      if (stage_work[k]) {
        stage_work[k][i] += u.work_stage[k];
        if (!energetic) tally.energy[NFIXED + tally_of[k]] += u.work_stage[k];
      }
    tally.energy[STRESS_RATE] += u.work_stress_rate;
    if (energetic) {
      energy[i] = u.energy;
      tally.energy[HEAT] -= in.heat;
      if (dt > 0.0) heat_due[i] = 0.0;
    }
    if (u.strain_rate > tally.max_strain_rate) {
      tally.max_strain_rate = u.strain_rate;
      tally.max_strain_rate_atom = atom->tag[i];
    }
  }
}

// The continuing run computed the force of step n with the velocity v(n-1/2)
// (artificial viscosity); setup had only v(n).  Where the velocity is
// unchanged since that step, carry the force over, so that "run 200" equals
// "run 100; run 100" and a restart continues exactly.
void FixSSPH::setup(int)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **fd = pair->fdiss;
  fdsave_live = true;
  for (int i = 0; i < atom->nlocal; i++) {
    const bool keep =
        saved[i] && v[i][0] == vsave[i][0] && v[i][1] == vsave[i][1] && v[i][2] == vsave[i][2];
    if (keep) {
      for (int k = 0; k < 3; k++) f[i][k] = fsave[i][k];
    } else {
      for (int k = 0; k < 6; k++) fdsave[i][k] = fd ? fd[i][k] : 0.0;
      // (the set-up force's heat, with v(n) for w, is owed over the first half step, in post_integrate)
      if (heat_kept) heat_kept[i] = fd && pair->ndiss == 7 ? heat_to_keep(fd[i], v[i]) : 0.0;
    }
    for (int k = 0; k < 3; k++) xprev[i][k] = x[i][k];
  }
}

void FixSSPH::initial_integrate(int)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  SSPHThreads::each_atom(atom->nlocal, std::max(1, comm->nthreads), [&](int i) {
    if (!(mask[i] & groupbit)) return true;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; k++) {
      v[i][k] += dtfm * f[i][k];
      x[i][k] += dtv * v[i][k];
    }
    return true;
  });
}

void FixSSPH::stop_invalid(int i, const char *quantity, double value)
{
  error->one(FLERR, Error::NOLASTLINE, "Fix ssph: atom {} has a {} {} {} at step {}", atom->tag[i],
             std::isfinite(value) ? "non-positive" : "non-finite", quantity, value,
             update->ntimestep);
}

// After every fix has moved its atoms: the displacement of the step.  The
// pair's gradient pass runs at the midpoint of the step on the list of its
// end: a list built at this step holds the midpoint pairs only if no atom
// moved more than the skin within the step.
void FixSSPH::post_integrate()
{
  double **x = atom->x;
  const double idt = 1.0 / dtv;
  const double skin2 = neighbor->skin * neighbor->skin;
  // the first atom with a non-finite position or a move beyond the skin
  const int bad = SSPHThreads::each_atom(atom->nlocal, std::max(1, comm->nthreads), [&](int i) {
    double d2 = 0.0;
    for (int k = 0; k < 3; k++) {
      const double d = x[i][k] - xprev[i][k];
      v_chord[i][k] = d * idt;
      half_move[i][k] = 0.5 * d;
      d2 += d * d;
    }
    return d2 <= skin2;
  });
  if (bad == atom->nlocal) {
    // the last force's dissipative parts with this step's velocity (post_force); also the first
    // step after a scheme without them, whose restored force may still hold them (setup)
    if (pair->fdiss || fdsave_live) {
      double heat = 0.0, art_power = 0.0;
      for (int i = 0; i < atom->nlocal; i++) {
        double q = 0.0;
        for (int k = 0; k < 3; k++) {
          q -= fdsave[i][k] * v_chord[i][k];
          art_power += fdsave[i][3 + k] * v_chord[i][k];
        }
        heat += q;
        if (heat_due) heat_due[i] += 0.5 * dtv * (heat_kept[i] + q);
      }
      energy_local[HEAT] += 0.5 * dtv * heat;
      energy_local[ART] += 0.5 * dtv * art_power;
      fdsave_live = pair->fdiss != nullptr;
      if (!fdsave_live)    // (its work is tallied: none is owed by a pass without dissipation)
        for (int i = 0; i < atom->nlocal; i++) std::fill(fdsave[i], fdsave[i] + 6, 0.0);
    }
    return;
  }
  for (int k = 0; k < 3; k++)
    if (!std::isfinite(x[bad][k])) stop_invalid(bad, "position", x[bad][k]);
  error->one(
      FLERR, Error::NOLASTLINE,
      "Fix ssph: atom {} moved {:.6g} in step {}, more than the neighbor "
      "skin {:.6g} (the pair's midpoint pass would miss pairs): the time step is too long for "
      "the atoms' speed; fix ssph/adjust_dt keeps it below the Courant limit and the move below "
      "half the skin (or a smaller fixed timestep); a larger skin alone moves the limit, not the "
      "cause",
      atom->tag[bad],
      2.0 * std::sqrt(half_move[bad][0] * half_move[bad][0] + half_move[bad][1] * half_move[bad][1] + half_move[bad][2] * half_move[bad][2]),
      update->ntimestep, neighbor->skin);
}

// the force pass's share of the ledger: its heat and artificial-stress power over the step
void FixSSPH::post_force(int)
{
  // velocity Verlet pairs the force of x(n+1) half with v(n+1/2), half with
  // v(n+3/2): the trapezoid of the dissipative forces' work, its second half
  // in the next step's post_integrate (the pass's own sum with w is the first)
  energy_local[HEAT] += 0.5 * dtv * pair->heat_power;
  energy_local[ART] += 0.5 * dtv * pair->art_power;
  double **f = atom->f, **fd = pair->fdiss;
  const bool heat_shares = heat_due && fd && pair->ndiss == 7;
  SSPHThreads::each_atom(atom->nlocal, std::max(1, comm->nthreads), [&](int i) {
    for (int k = 0; k < 3; k++) fsave[i][k] = f[i][k];
    if (fd)
      for (int k = 0; k < 6; k++) fdsave[i][k] = fd[i][k];
    // (the heat owed: the pair's shares over this half step, the rest kept for the next)
    if (heat_shares) {
      heat_due[i] += 0.5 * dtv * fd[i][6];
      heat_kept[i] = heat_to_keep(fd[i], v_chord[i]);
    } else if (heat_kept) {
      heat_kept[i] = 0.0;
    }
    return true;
  });
}

void FixSSPH::final_integrate()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  // the first atom with a non-finite velocity
  const int bad = SSPHThreads::each_atom(atom->nlocal, std::max(1, comm->nthreads), [&](int i) {
    bool finite = true;
    if (mask[i] & groupbit) {
      const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
      for (int k = 0; k < 3; k++) {
        v[i][k] += dtfm * f[i][k];
        finite = finite && std::isfinite(v[i][k]);
      }
    }
    for (int k = 0; k < 3; k++) {
      vsave[i][k] = v[i][k];
      xprev[i][k] = x[i][k];
    }
    saved[i] = 1;
    return finite;
  });
  if (bad < atom->nlocal)
    for (int k = 0; k < 3; k++)
      if (!std::isfinite(v[bad][k])) stop_invalid(bad, "velocity", v[bad][k]);
}

/* ---------------------------------------------------------------------- */

void FixSSPH::grow_arrays(int nmax)
{
  peratom.grow(memory, nmax);
}

void FixSSPH::copy_arrays(int i, int j, int)
{
  peratom.copy(i, j);
}

// New atoms (create_atoms after the fix): density unset (the next step sets
// rho0 and the EOS history of the atom's material), stress-free, at rest.
void FixSSPH::set_arrays(int i)
{
  peratom.set(i);
  for (int k = 0; k < 3; k++) xprev[i][k] = atom->x[i][k];
}

int FixSSPH::pack_exchange(int i, double *buf)
{
  return peratom.pack(SSPHPerAtom::EXCHANGE, i, buf);
}

int FixSSPH::unpack_exchange(int i, double *buf)
{
  peratom.set(i);    // what the record omits starts afresh, not as the slot's last atom
  return peratom.unpack(SSPHPerAtom::EXCHANGE, i, buf);
}

// restart record: its count, then the RESTART arrays the scene uses, in the
// layout the global record names
int FixSSPH::pack_restart(int i, double *buf)
{
  buf[0] = 1 + peratom.pack(SSPHPerAtom::RESTART, i, buf + 1);
  return static_cast<int>(buf[0]);
}

void FixSSPH::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const double *rec = &extra[nlocal][m];
  const int count = static_cast<int>(rec[0]);
  int head = 1;
  std::vector<SSPHPerAtom::Entry> layout = file_layout;
  if (legacy_file) {
    // SSPH 1.0.0 and before: a flag of the EOS history, then a fixed layout
    head = 2;
    layout = layout_of_1_0_0(rec[1] == 1.0);
    for (const auto &e : layout)
      if (e.name != "ssph:eos" && !peratom.on(e.name)) peratom.use(e.name, true, memory);
    if (rec[1] == 1.0) {
      peratom.use("ssph:eos", true, memory, 2);
      legacy_history = true;
    }
  }
  int expect = head;
  for (const auto &e : layout) expect += e.cols;
  if (count != expect)
    error->one(FLERR,
               "Fix ssph: the restart file holds {} values per atom, its layout {} values (the file was "
               "written by SSPH {}, read by SSPH " SSPH_VERSION ")",
               count, expect, version_name(file_version));
  peratom.set(nlocal);
  peratom.unpack_layout(layout, SSPHPerAtom::RESTART, nlocal, rec + head);
}

// The per-atom record of SSPH 1.0.0 (after its count and history flag), with or
// without the EOS history and the compaction and tensile work
std::vector<SSPHPerAtom::Entry> FixSSPH::layout_of_1_0_0(bool history)
{
  std::vector<SSPHPerAtom::Entry> layout = {{"ssph:rho", 1}, {"ssph:S", 6}};
  if (history) layout.push_back({"ssph:eos", 2});
  for (const auto &e : std::vector<SSPHPerAtom::Entry>{
           {"ssph:fsave", 3}, {"ssph:vsave", 3}, {"ssph:fdsave", 6}, {"ssph:saved", 1}})
    layout.push_back(e);
  if (history) {
    layout.push_back({"ssph:w_compaction", 1});
    layout.push_back({"ssph:w_tensile", 1});
  }
  return layout;
}

int FixSSPH::maxsize_restart()
{
  return 1 + peratom.maxsize(SSPHPerAtom::RESTART, ssph::max_history_width());
}

int FixSSPH::size_restart(int)
{
  return 1 + peratom.size(SSPHPerAtom::RESTART);
}

double FixSSPH::memory_usage()
{
  return peratom.bytes(atom->nmax);
}

/* ---------------------------------------------------------------------- */

// the place of the ledger's process k in the global vector (0-based): the
// first two after the artificial stress, the third after the shear energy,
// the rest after the softening (new processes append)
int FixSSPH::vector_place(int process)
{
  static const int first[3] = {2, 3, 8};
  return process < 3 ? first[process] : V_FIXED + process - 3;
}

double FixSSPH::compute_vector(int n)
{
  const int nproc = static_cast<int>(energy_local.size()) - NFIXED;
  auto ledger = [&](int k) {
    double all = 0.0;
    MPI_Allreduce(&energy_local[k], &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
  };
  if (n == V_HEAT) return ledger(HEAT);
  if (n == V_ART) return ledger(ART);
  if (n == V_STRESS_RATE) return ledger(STRESS_RATE);
  for (int k = 0; k < nproc; k++)
    if (n == vector_place(k)) return ledger(NFIXED + k);
  if (n == V_SOFTENING) return softened;
  double e[3];
  state_energies(e);
  if (n != V_TOTAL) return e[n - V_KINETIC];
  std::vector<double> all(energy_local.size());
  MPI_Allreduce(energy_local.data(), all.data(), all.size(), MPI_DOUBLE, MPI_SUM, world);
  // (in the order of the vector)
  auto process = [&](int k) {
    return k < nproc ? all[NFIXED + k] : 0.0;
  };
  double total = all[HEAT] - all[ART] + process(0) + process(1) - all[STRESS_RATE] + e[0] + e[1] +
      e[2] + process(2);
  for (int k = 3; k < nproc; k++) total += process(k);
  return total + softened;
}

// kinetic, elastic bulk and elastic shear energy of the fix group's SPH atoms,
// summed over the ranks (the elastic energies as compute ssph/atom ebulk, eshear)
void FixSSPH::state_energies(double *e)
{
  double local[3] = {0.0, 0.0, 0.0};
  const SSPHModel &model_of_run = *model();
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const ssph::Material *mat = model_of_run.material(atom->type[i]);
    if (!mat) continue;
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    local[0] += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    if (rho[i] <= 0.0) continue;    // not yet updated
    const auto stored = ssph::elastic_energy(*mat, m, rho[i], eos ? eos[i] : nullptr, S[i], pressure[i],
                                             damage_of(i, model_of_run.type2mat[atom->type[i]]),
                                             energy ? energy[i] : 0.0);
    local[1] += stored.bulk;
    local[2] += stored.shear;
  }
  local[0] *= force->mvv2e;
  MPI_Allreduce(local, e, 3, MPI_DOUBLE, MPI_SUM, world);
}

// The global record: two numbers, a mark of the named layout (-1) and the
// plugin's version (major * 10000 + minor * 100 + patch), then a text of
// lines "<what> <values>": the ledger by name (summed over the ranks; rank 0
// takes it on reading), the softening energy, the stiffness of the state, the
// per-atom layout (name and width of each array of the per-atom records) and
// the laws of the scene.  A file of SSPH 1.0.0 or before holds numbers only:
// its count (NENERGY, + 2, + 3 = 5, 7, 8), five tallies (heat, art,
// compaction, tensile, stress-rate), the softening energy, the stiffness and
// the version.
void FixSSPH::write_restart(FILE *fp)
{
  std::vector<double> all(energy_local.size());
  MPI_Allreduce(energy_local.data(), all.data(), all.size(), MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  std::string text = "ledger";
  for (std::size_t k = 0; k < all.size(); k++) text += fmt::format(" {} {}", ledger_names[k], all[k]);
  text += fmt::format("\nsoftened {}\nstiffness {}\nperatom {}\nlaws {}\n", softened, stiffness,
                      peratom.layout(SSPHPerAtom::RESTART), scene_laws());
  const double head[2] = {-1.0, static_cast<double>(SSPH_VERSION_NUMBER)};
  int size = sizeof(head) + text.size() + 1;
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(head, sizeof(double), 2, fp);
  fwrite(text.c_str(), 1, text.size() + 1, fp);
}

void FixSSPH::restart(char *buf)
{
  const auto *all = reinterpret_cast<double *>(buf);
  std::fill(energy_local.begin(), energy_local.end(), 0.0);
  auto take = [&](const std::string &name, double value) {
    for (std::size_t k = 0; k < ledger_names.size(); k++)
      if (ledger_names[k] == name) {
        if (comm->me == 0) energy_local[k] = value;
        return true;
      }
    return false;
  };
  std::string dropped;
  file_layout.clear();
  file_laws.clear();
  if (all[0] == -1.0) {
    file_version = static_cast<int>(all[1]);
    std::istringstream text(std::string(buf + 2 * sizeof(double)));
    std::string line;
    while (std::getline(text, line)) {
      std::istringstream in(line);
      std::string what;
      in >> what;
      if (what == "ledger") {
        std::string name, value;
        while (in >> name >> value)
          if (!take(name, std::stod(value))) dropped += " " + name;
      } else if (what == "softened") {
        in >> line;
        softened = std::stod(line);
      } else if (what == "stiffness") {
        in >> line;
        stiffness = std::stod(line);
      } else if (what == "peratom") {
        std::string rest;
        std::getline(in, rest);
        file_layout = SSPHPerAtom::parse_layout(rest);
      } else if (what == "laws") {
        std::getline(in >> std::ws, file_laws);
      }
    }
    // the arrays the file holds are read (their width as the file's where the scene sets it)
    for (const auto &e : file_layout) peratom.use(e.name, true, memory, e.name == "ssph:eos" ? e.cols : 0);
  } else if (all[0] == 5 || all[0] == 7 || all[0] == 8) {
    const char *legacy[5] = {"heat", "art", "compaction", "tensile", "stress_rate"};
    for (int k = 0; k < 5; k++) take(legacy[k], all[1 + k]);
    const bool stiff = all[0] >= 7;
    softened = stiff ? all[6] : 0.0;
    stiffness = stiff ? all[7] : 1.0;
    file_version = all[0] == 8 ? static_cast<int>(all[8]) : 0;
    legacy_file = true;
  } else {
    error->all(FLERR,
               "Fix ssph: the restart file's record ({} values) is of another version of the "
               "plugin than SSPH " SSPH_VERSION,
               all[0]);
  }
  if (file_version != SSPH_VERSION_NUMBER && comm->me == 0)
    utils::logmesg(lmp,
                   "Fix ssph: the restart file was written by SSPH {}, read by SSPH " SSPH_VERSION
                   "\n",
                   version_name(file_version));
  if (!dropped.empty() && comm->me == 0)
    utils::logmesg(lmp, "Fix ssph: the restart file's tallies of{} are of laws this plugin lacks (not read)\n",
                   dropped);
}

// What compute ssph/atom can give: the named columns of the per-atom table,
// then the quantities derived from the state, then those of the laws (0 for
// an atom whose law has no such quantity).  Values of the last state update;
// 0 for an atom whose type has no material.  Without a model: the names and
// units only (no values).
std::vector<FixSSPH::Output> FixSSPH::outputs(const SSPHModel *m)
{
  std::vector<Output> out;
  // the stress models' arrays need a face of the model (named where the scene has none)
  for (const auto &c : peratom.columns()) {
    std::string needs;
    for (const auto &law : ssph::laws()) {
      if (law.kind != ssph::LawKind::STRESS_MODEL) continue;
      if (c.array != "ssph:" + law.name &&
          (law.processes.empty() || c.array != "ssph:w_" + law.processes[0].name))
        continue;
      bool faced = false;
      for (auto *ifix : modify->get_fix_list()) {
        auto *face = dynamic_cast<SSPHStressFace *>(ifix);
        faced = faced || (face && &face->stress_law() == &law);
      }
      if (m)
        for (const auto &mat : m->materials) faced = faced || mat.fracture_law == &law;
      if (!faced)
        needs = law.make_stress_model ? "a material with fracture " + law.name + ": " + law.summary
                                      : "the stress model " + law.name + ": " + law.summary;
    }
    if (c.array == "ssph:e" && !(m && m->plan.internal_energy))
      needs = "a material whose EOS has the internal energy";
    out.push_back({c.name, c.unit, c.value, needs});
  }
  Atom *at = atom;    // (its arrays move as atoms are added: read them at the call)
  FixSSPH *f = this;
  auto mass = [at](int i) {
    return at->rmass ? at->rmass[i] : at->mass[at->type[i]];
  };
  auto energy = [=](int i) {
    const auto *mat = m->material(at->type[i]);
    return mat ? ssph::elastic_energy(*mat, mass(i), f->rho[i], f->eos ? f->eos[i] : nullptr, f->S[i],
                                      f->pressure[i], f->damage_of(i, m->type2mat[at->type[i]]),
                                      f->energy ? f->energy[i] : 0.0)
               : ssph::ElasticEnergy{0.0, 0.0};
  };
  out.push_back({"vonmises", "Pa", [=](int i) { return std::sqrt(3.0 * ssph::second_invariant(f->S[i])); }, ""});
  out.push_back({"nneigh", "", [=](int i) {
                   return i < f->gradient->rows() ? f->gradient->neighbours[i][0] : 0.0;
                 }, ""});
  out.push_back({"corrected", "", [=](int i) { return f->correction_rank[i] == m->dim ? 1.0 : 0.0; }, ""});
  out.push_back({"energy", "J", [=](int i) {
                   const auto e = energy(i);
                   return e.bulk + e.shear;
                 }, ""});
  out.push_back({"ebulk", "J", [=](int i) { return energy(i).bulk; }, ""});
  out.push_back({"eshear", "J", [=](int i) { return energy(i).shear; }, ""});
  out.push_back({"phi", "", [=](int i) {
                   const auto *mat = m->material(at->type[i]);
                   return mat ? f->rho[i] / mat->rho0 : 0.0;
                 }, ""});
  out.push_back({"yield", "Pa", [=](int i) {
                   const auto *mat = m->material(at->type[i]);
                   return mat ? std::max(0.0, mat->yield_stress(f->rho[i], f->pressure[i])) : 0.0;
                 }, ""});
  // the EOS laws' history and outputs, by name: where each sits among those of each material
  for (const auto &name : ssph::law_output_names(ssph::LawKind::EOS)) {
    std::vector<int> index(m ? m->materials.size() : 0, -1);
    std::string unit;
    for (std::size_t k = 0; k < index.size(); k++) {
      int n = 0;
      const auto *law = m->materials[k].eos_law;
      for (const auto *list : {&law->history, &law->outputs})
        for (const auto &q : *list) {
          if (q.name == name) index[k] = n;
          n++;
        }
    }
    for (const auto &law : ssph::laws())
      for (const auto *list : {&law.history, &law.outputs})
        for (const auto &q : *list)
          if (q.name == name) unit = q.unit;
    out.push_back({name, unit, [=](int i) {
                     const int k = m->type2mat[at->type[i]];
                     if (k < 0 || index[k] < 0) return 0.0;
                     return m->materials[k].eos->output(index[k], f->rho[i], f->eos ? f->eos[i] : nullptr);
                   }, ""});
  }
  return out;
}

double FixSSPH::damage_of(int i, int k) const
{
  if (k < 0 || k >= static_cast<int>(stages_of.size())) return 0.0;
  double D = 0.0;
  for (const auto &st : stages_of[k])
    if (st.state >= 0 && (atom->mask[i] & st.groupbit) && model_state[st.state])
      D = std::max(D, st.model->damage(model_state[st.state][i]));
  return D;
}

const double *FixSSPH::work_of(const std::string &process) const
{
  for (std::size_t k = NFIXED; k < ledger_names.size(); k++)
    if (ledger_names[k] == process) return work[k - NFIXED];
  return nullptr;
}

// "1.2.3" of major * 10000 + minor * 100 + patch; 0: a file of a version before 1.0.0
std::string FixSSPH::version_name(int number)
{
  if (number <= 0) return "before 1.0.0";
  return fmt::format("{}.{}.{}", number / 10000, number / 100 % 100, number % 100);
}
