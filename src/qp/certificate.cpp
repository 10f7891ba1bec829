// placeholder: being implemented
namespace steepwalk::qp {}
