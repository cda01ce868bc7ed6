// What stood in the way of a failed path search (heptaplan/result.hpp's Obstruction): plain
// read-only attributes of PathReport.obstruction.
#include "bindings.hpp"

namespace heptaplan::python {

void bind_obstruction(py::module_& m) {
  py::class_<Contact>(m, "Contact", "A link's deepest point inside, or within min_clearance of, one obstacle.")
      .def_readonly("link", &Contact::link, "1-based")
      .def_readonly("obstacle", &Contact::obstacle, "0-based, in the scene's `obstacles:` list order")
      .def_readonly("circle", &Contact::circle, "the obstacle is a circle (else a polygon)")
      .def_readonly("depth", &Contact::depth,
                    "m the link itself enters by (not grown by min_clearance); <= 0: the clearance left is -depth")
      .def_readonly("r", &Contact::r, "where it is deepest, in [0, 1]")
      .def("__repr__", [](const Contact& c) { return "Contact(" + describe(c) + ")"; });
  py::class_<JointExcursion>(m, "JointExcursion", "A joint's worst point outside its range.")
      .def_readonly("joint", &JointExcursion::joint, "1-based")
      .def_readonly("excess", &JointExcursion::excess, "rad beyond the limit")
      .def_readonly("above", &JointExcursion::above, "beyond joint_max (else below joint_min)")
      .def_readonly("r", &JointExcursion::r)
      .def("__repr__", [](const JointExcursion& e) { return "JointExcursion(" + describe(e) + ")"; });
  py::class_<Obstruction>(m, "Obstruction", "What stood in the way of the closest candidate a failed search saw.")
      .def_readonly("closest", &Obstruction::closest, "the candidate JointPath analysed, or None")
      .def_readonly("contacts", &Obstruction::contacts, "the deepest few Contacts, deepest first")
      .def_readonly("excursions", &Obstruction::excursions, "the worst few JointExcursions, worst first")
      .def_readonly("advice", &Obstruction::advice, "what to try next, most promising first");
}

}  // namespace heptaplan::python
