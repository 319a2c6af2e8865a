#pragma once
// Private to source/io/ (HDF5's C API is not part of softpack's installed headers).

#include <hdf5.h>

namespace softpack
{
  /** HDF5's automatic error printing off while it lives (no HDF5-DIAG lines on the terminal):
   * the readers turn every failure into one message of their own. */
  struct QuietHdf5
  {
    H5E_auto2_t handler = nullptr;
    void *      data    = nullptr;
    QuietHdf5()
    {
      H5Eget_auto2(H5E_DEFAULT, &handler, &data);
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, handler, data); }
    QuietHdf5(const QuietHdf5 &)            = delete;
    QuietHdf5 &operator=(const QuietHdf5 &) = delete;
  };
} // namespace softpack
