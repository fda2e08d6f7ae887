// SPDX-License-Identifier: BSD-3-Clause
// The posterior over the source (DESIGN §2), the updater of the POMDP vocabulary. Its
// weights reach Python as a read-only numpy view of the library's own array, without a
// copy: weights[z, y, x] are the raw weights of the box's sites, probabilities are
// weights * scale.
#include "inference/posterior.hpp"

#include <array>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "python/bindings.hpp"

namespace olfsearch::python {

namespace {

py::array weights_view(const inference::Posterior& p, py::handle owner) {
  const inference::SiteBox& box = p.box();
  const auto width = static_cast<py::ssize_t>(box.width());
  const auto rows = static_cast<py::ssize_t>(box.rows());
  const auto layers = static_cast<py::ssize_t>(box.layers());
  const auto stride = static_cast<py::ssize_t>(p.row_stride());
  constexpr auto item = static_cast<py::ssize_t>(sizeof(double));
  py::array view(py::dtype::of<double>(), {layers, rows, width}, {rows * stride * item, stride * item, item},
                 p.weights(), owner);
  // The posterior keeps its invariants (no negative weight, the row segments) only if
  // nothing else writes its weights.
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

py::tuple as_tuple(plume::Site s) { return py::make_tuple(s.x, s.y, s.z); }

}  // namespace

void bind_posterior(py::module_& m) {
  py::class_<inference::Posterior>(
      m, "Posterior", "The posterior over the source position on a box of candidate sites.")
      .def_property_readonly(
          "weights",
          [](py::object self) {
            return weights_view(self.cast<const inference::Posterior&>(), self);
          },
          "The raw weights as a read-only numpy view [z, y, x] of the box (no copy); probabilities "
          "are "
          "weights * scale.")
      .def_property_readonly("scale", &inference::Posterior::scale)
      .def(
          "probabilities",
          [](py::object self) {
            const auto& p = self.cast<const inference::Posterior&>();
            return weights_view(p, self).attr("__mul__")(p.scale());
          },
          "The probabilities of the box's sites, [z, y, x] (a new array).")
      .def_property_readonly(
          "box",
          [](const inference::Posterior& p) {
            return py::make_tuple(as_tuple(p.box().lo), as_tuple(p.box().hi));
          },
          "The box's corners (lo, hi), inclusive; weights[z, y, x] is site lo + (x, y, z).")
      .def_property_readonly("live_box",
                             [](const inference::Posterior& p) {
                               const auto b = p.live_box();
                               return py::make_tuple(as_tuple(b.lo), as_tuple(b.hi));
                             })
      .def("update", &inference::Posterior::update, py::arg("searcher"), py::arg("observation"),
           "Bayes' rule for `observation` made at `searcher` (which is not the source).")
      .def("exclude", &inference::Posterior::exclude, py::arg("site"))
      .def(
          "predictive",
          [](const inference::Posterior& p, plume::Site searcher) {
            const inference::Predictive law = p.predictive(searcher);
            py::dict d;
            d["found"] = law.found;
            d["outcome"] = law.outcome;
            return d;
          },
          py::arg("searcher"),
          "The law of the next step at `searcher`: {'found': P(source there), 'outcome': "
          "[P(outcome k)]}.")
      .def("entropy", &inference::Posterior::entropy_nats, "In nats.")
      .def("entropy_bits", &inference::Posterior::entropy_bits)
      .def("mass", &inference::Posterior::mass, py::arg("site"))
      .def("map_site", &inference::Posterior::map_site)
      .def("mean", &inference::Posterior::mean)
      .def("live_cells", &inference::Posterior::live_cells)
      .def("total", &inference::Posterior::total);
}

}  // namespace olfsearch::python
